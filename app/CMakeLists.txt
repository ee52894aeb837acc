# locoid_app: the commands as typed requests and results, one file pair per command (identify,
# score, synth, learn, walk, eval, suite, bvh) and the option spellings both front ends accept.
# cli/ (flags -> request -> exit code) and python/ (keywords -> request -> objects) call it; it
# does the work (reading files, calling the libraries, writing atomically) and throws the
# libraries' exceptions. No CLI11 and no pybind11 here.
locoid_add_library(app
  SOURCES option_values.cpp identify.cpp score.cpp synth.cpp learn.cpp walk.cpp eval.cpp
          suite.cpp bvh.cpp view.cpp
  PUBLIC locoid::suite locoid::ident locoid::synthetic locoid::metrics locoid::locomotion
         locoid::io locoid::skeleton locoid::rotation nlohmann_json::nlohmann_json)
