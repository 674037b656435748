# The developer tooling that ./dev.sh test relies on.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME dev_lsan_tracer_crashes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_lsan_tracer_crashes.py)
set_tests_properties(dev_lsan_tracer_crashes PROPERTIES LABELS "dev")
