glint_test(scene DEPS glint_reference_analytic)
