# Fractal curves (Koch family, L-systems, space-filling), mountain profiles,
# plots and fractal dimension estimates.
glint_module(curves DEPS glint::core glm::glm)
