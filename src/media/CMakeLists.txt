# EXR keyframes (OpenEXR 3.1) and zoom videos (FFmpeg's libraries) of escape-time renders.
# OpenEXR through pkg-config: Debian 12's Imath CMake package names files it does not ship.
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR>=3.1)
pkg_check_modules(AVCODEC REQUIRED IMPORTED_TARGET libavcodec)
pkg_check_modules(AVFORMAT REQUIRED IMPORTED_TARGET libavformat)
pkg_check_modules(SWSCALE REQUIRED IMPORTED_TARGET libswscale)
pkg_check_modules(AVUTIL REQUIRED IMPORTED_TARGET libavutil)
glint_module(media DEPS glint::core glint::color glint::escape
             PRIVATE_DEPS PkgConfig::OPENEXR PkgConfig::AVFORMAT PkgConfig::AVCODEC PkgConfig::SWSCALE
                          PkgConfig::AVUTIL)
