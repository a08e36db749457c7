articula_module(geometry PUBLIC_DEPS Eigen3::Eigen articula::image)
