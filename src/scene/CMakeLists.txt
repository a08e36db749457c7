articula_module(scene PUBLIC_DEPS articula::kinematics articula::animation articula::common Eigen3::Eigen PRIVATE_DEPS yaml-cpp)
