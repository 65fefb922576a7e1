usv_test(test_planner SOURCES test_zones.cpp test_turn_radius.cpp test_dubins.cpp
         test_planner.cpp test_replan.cpp DEPS usv_planner)

# usv-plan: a bad pose is a clear error, a good one prints the path.
add_test(NAME usv_plan.RejectsAMalformedPose
         COMMAND usv-plan --usv 10,abc,90 --auv 0,0,0)
set_tests_properties(usv_plan.RejectsAMalformedPose PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "option --usv: 'abc' is not a finite number")
add_test(NAME usv_plan.RejectsAPoseWithTwoNumbers COMMAND usv-plan --usv 10,20 --auv 0,0,0)
set_tests_properties(usv_plan.RejectsAPoseWithTwoNumbers PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "expected x_m,y_m,heading_deg")
add_test(NAME usv_plan.PrintsThePathAsJson
         COMMAND usv-plan --usv -200,30,45 --auv 0,0,0 --json)
set_tests_properties(usv_plan.PrintsThePathAsJson PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "\"length_m\": [0-9.]+, \"planning_time_s\"")
add_test(NAME usv_plan.FailingExitCode COMMAND usv-plan --usv 1,2 --auv 0,0,0)
set_tests_properties(usv_plan.FailingExitCode PROPERTIES LABELS unit WILL_FAIL TRUE)

usv_test(test_lockstep_planner SOURCES test_lockstep_planner.cpp DEPS usv_lockstep usv_control)
