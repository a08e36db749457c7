articula_module(io PUBLIC_DEPS articula::geometry articula::image articula::common
                PRIVATE_DEPS assimp::assimp PNG::PNG PkgConfig::TURBOJPEG OpenEXR::OpenEXR)
