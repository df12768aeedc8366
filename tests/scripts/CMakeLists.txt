# The scripts as a user runs them: each user-facing one (and fuzz.sh, whose
# fresh-clone failure this was written for) from a clean copy of the
# repository, in a cheap real mode (clean_copy_test.sh says which).
add_test(NAME scripts.run_from_a_clean_copy
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clean_copy_test.sh $<TARGET_FILE:liondance>
                 ${CMAKE_CURRENT_BINARY_DIR}/clean_copy)
set_tests_properties(scripts.run_from_a_clean_copy PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
