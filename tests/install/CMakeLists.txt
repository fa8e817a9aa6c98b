# `cmake --install` into a temporary prefix, then one trial and a short evolution from another
# working directory with the installed programs and configs alone (needs the programs built).
add_test(NAME install.TrialAndEvolutionFromAPrefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install.TrialAndEvolutionFromAPrefix PROPERTIES TIMEOUT 180 LABELS install)
