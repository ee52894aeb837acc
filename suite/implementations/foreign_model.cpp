#include "suite/implementations/foreign_model.hpp"

#include <optional>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "reference/io/model_file_attributes.hpp"

namespace locoid::suite {
namespace {

/// A model file's own `status` or `message` (/model attribute, docs/file_formats.md) as text.
std::optional<std::string> text_attribute(const io::Attributes& attributes, const char* name) {
  const auto found = attributes.find(name);
  if (found == attributes.end()) return std::nullopt;
  return std::visit(
      [](const auto& value) -> std::string {
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
          return value;
        else
          return std::to_string(value);
      },
      found->second);
}

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

/// The model against the data it was made from and the order asked for.
void check_model(const io::ModelFile& file,
                 std::span<const Experiment> experiments,
                 Eigen::Index order,
                 const std::string& who) {
  const StateSpaceModel& model = file.model;
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  const Eigen::Index n = model.states();
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(who + ": " + what +
                             " (hint: /model/A is n x n, B n x m, C p x n, D p x m, row-major, "
                             "as docs/file_formats.md says)");
  };
  if (model.A.cols() != n) fail("A is " + shape(model.A) + ", expected a square matrix");
  if (model.B.rows() != n || model.B.cols() != m)
    fail("B is " + shape(model.B) + ", expected " + std::to_string(n) + " x " + std::to_string(m));
  if (model.C.rows() != p || model.C.cols() != n)
    fail("C is " + shape(model.C) + ", expected " + std::to_string(p) + " x " + std::to_string(n));
  if (model.D.rows() != p || model.D.cols() != m)
    fail("D is " + shape(model.D) + ", expected " + std::to_string(p) + " x " + std::to_string(m));
  if (order > 0 && n != order)
    fail("the model has order " + std::to_string(n) +
         ", the suite asked for {order} = " + std::to_string(order));
  if (!file.x0.empty() && file.x0.size() != experiments.size())
    fail("/model/x0 holds " + std::to_string(file.x0.size()) + " initial states, the dataset has " +
         std::to_string(experiments.size()) + " experiments");
  for (std::size_t j = 0; j < file.x0.size(); ++j)
    if (file.x0[j].size() != n)
      fail("x0 " + std::to_string(j) + " has " + std::to_string(file.x0[j].size()) +
           " entries, expected " + std::to_string(n) + " (the order)");
}

}  // namespace

Identification foreign_identification(const io::ModelFile& file,
                                      std::span<const Experiment> experiments,
                                      Eigen::Index order,
                                      Eigen::Index block_rows,
                                      const std::string& who) {
  check_model(file, experiments, order, who);
  Identification out;
  IdentifyResult& result = out.result;
  result.model = file.model;
  result.x0 = file.x0;
  result.singular_values = file.singular_values;
  result.operating_point = file.operating_point;
  result.order = file.model.states();
  result.block_rows = block_rows;
  const std::optional<std::string> status = text_attribute(file.attributes, "status");
  out.status = status.value_or("success");
  out.status_source = status ? "model_file" : "none";
  out.message = text_attribute(file.attributes, "message").value_or("");
  out.singular_values_of =
      text_attribute(file.attributes, "singular_values_of").value_or(kPoMoespSingularValues);
  out.method = text_attribute(file.attributes, "method").value_or("");
  try {
    out.stage_seconds = io::read_stage_seconds(file.attributes);
  } catch (const std::exception& e) {
    throw std::runtime_error(who + ": " + e.what());
  }
  return out;
}

}  // namespace locoid::suite
