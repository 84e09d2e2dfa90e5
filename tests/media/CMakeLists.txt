# The media module's tests read its EXR files and videos back through OpenEXR and
# FFmpeg directly, not through glint's reader, and run the command line end to end.
glint_test(media DEPS PkgConfig::OPENEXR PkgConfig::AVFORMAT PkgConfig::AVCODEC PkgConfig::SWSCALE
           PkgConfig::AVUTIL)
add_dependencies(glint_media_tests glint_cli)
