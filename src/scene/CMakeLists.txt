articula_module(scene PUBLIC_DEPS articula::kinematics articula::animation articula::geometry articula::common Eigen3::Eigen PRIVATE_DEPS articula::image yaml-cpp nlohmann_json::nlohmann_json)
