glint_module(scene DEPS glint::core glint::color glint::geometry glint::io glint::render glint::terrain nlohmann_json::nlohmann_json)
# nlohmann-json is header-only and large: compiled once for the module.
target_precompile_headers(glint_scene PRIVATE <nlohmann/json.hpp>)
