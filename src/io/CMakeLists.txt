articula_module(io PUBLIC_DEPS articula::geometry articula::image articula::common
                PRIVATE_DEPS assimp::assimp nlohmann_json::nlohmann_json PNG::PNG PkgConfig::TURBOJPEG OpenEXR::OpenEXR)
