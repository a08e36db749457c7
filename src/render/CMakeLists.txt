articula_module(render PUBLIC_DEPS articula::geometry articula::image articula::common Eigen3::Eigen PRIVATE_DEPS PkgConfig::OSMESA)
