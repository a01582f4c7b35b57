# Every dependency is a Debian package; tools/setup.sh installs them.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD 3.0 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# Only ceres/jet.h (header-only forward-mode autodiff) is used, so we do not
# link libceres and do not pull in glog/gflags.
find_path(VIGIL_CERES_INCLUDE_DIR ceres/jet.h REQUIRED)
if(NOT TARGET vigil_ceres_jet)
  add_library(vigil_ceres_jet INTERFACE)
  target_include_directories(vigil_ceres_jet SYSTEM INTERFACE
    $<BUILD_INTERFACE:${VIGIL_CERES_INCLUDE_DIR}>)
endif()
