articula_module(animation PUBLIC_DEPS Eigen3::Eigen)
