"""`pip install --no-build-isolation .`: builds the extension and the package with CMake
(scikit-build 0.16, Debian's python3-skbuild) and installs python/locoid as the package `locoid`
(docs/install.md). Only the module and what it links are built: no tests, no benchmarks, no
command; the CMake target install-python installs just the package folder."""

import re
import sys
from pathlib import Path

from skbuild import setup

HERE = Path(__file__).resolve().parent
VERSION = re.search(r"project\(locoid VERSION ([0-9.]+)",
                    (HERE / "CMakeLists.txt").read_text()).group(1)

setup(
    name="locoid",
    version=VERSION,
    description="Multi-dataset PO-MOESP identification and locomotion models (C++ core)",
    license="BSD-3-Clause",
    packages=["locoid"],
    package_dir={"": "python"},
    package_data={"locoid": ["*.pyi", "py.typed"]},
    python_requires=">=3.9",
    install_requires=["numpy"],
    cmake_install_dir="python",
    cmake_install_target="install-python",
    cmake_args=[
        "-GNinja",
        f"-DPython_EXECUTABLE={sys.executable}",
        "-DLOCOID_PYTHON=ON",
        "-DLOCOID_TESTS=OFF",
        "-DLOCOID_BENCHMARKS=OFF",
        "-DLOCOID_PYTHON_INSTALL_DIR=.",
    ],
)
