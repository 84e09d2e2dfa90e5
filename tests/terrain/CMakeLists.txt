# The terrain tests measure what they generate with the curves module's dimension estimators.
glint_test(terrain DEPS glint::curves)
