"""The package imports from build/python with Debian's interpreter, and says what it holds."""

import locoid


def test_import_names_the_api():
    for name in ["identify", "Model", "Dataset", "load_model", "read_dataset", "write_dataset",
                 "score", "read_bvh", "Error", "DataError", "FileError", "InternalError"]:
        assert hasattr(locoid, name), name
    assert callable(locoid.synth.lti) and callable(locoid.suite.run)
    assert issubclass(locoid.DataError, locoid.Error) and issubclass(locoid.DataError, ValueError)
