# The browser explorer's server (glint serve): cpp-httplib from Debian, and
# the web app's files compiled in as byte arrays.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(web_source ${CMAKE_CURRENT_BINARY_DIR}/web_files.cpp)
add_custom_command(OUTPUT ${web_source}
                   COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUTPUT=${web_source}
                           -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
                   DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
                   COMMENT "Embedding the web app's files")
glint_module(serve DEPS glint::core glint::color glint::curves glint::escape glint::scene glint::terrain
             PRIVATE_DEPS PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_sources(glint_serve PRIVATE ${web_source})
