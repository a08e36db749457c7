articula_module(geometry PUBLIC_DEPS Eigen3::Eigen PRIVATE_DEPS articula::image)
