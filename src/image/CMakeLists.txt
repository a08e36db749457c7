articula_module(image PUBLIC_DEPS Eigen3::Eigen)
