# The explorer in a real headless browser: Debian's chromium driven through
# chromium-driver by python3-selenium, with pytest. Screenshots of failures
# (and of the page) go into this build folder.
add_test(NAME browser
         COMMAND ${CMAKE_COMMAND} -E env GLINT_CLI=$<TARGET_FILE:glint_cli>
                 GLINT_BROWSER_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}
                 /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(browser PROPERTIES LABELS browser TIMEOUT 600)
