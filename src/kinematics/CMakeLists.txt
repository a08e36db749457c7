articula_module(kinematics PUBLIC_DEPS Eigen3::Eigen)
