# EXR keyframes (OpenEXR 3.1) and zoom videos (FFmpeg's libraries) of escape-time renders.
# OpenEXR through pkg-config: Debian 12's Imath CMake package names files it does not ship. GLOBAL:
# the tests read the files back through these libraries themselves.
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET GLOBAL OpenEXR>=3.1)
pkg_check_modules(AVCODEC REQUIRED IMPORTED_TARGET GLOBAL libavcodec)
pkg_check_modules(AVFORMAT REQUIRED IMPORTED_TARGET GLOBAL libavformat)
pkg_check_modules(SWSCALE REQUIRED IMPORTED_TARGET GLOBAL libswscale)
pkg_check_modules(AVUTIL REQUIRED IMPORTED_TARGET GLOBAL libavutil)
glint_module(media DEPS glint::core glint::color glint::escape
             PRIVATE_DEPS PkgConfig::OPENEXR PkgConfig::AVFORMAT PkgConfig::AVCODEC PkgConfig::SWSCALE
                          PkgConfig::AVUTIL)
