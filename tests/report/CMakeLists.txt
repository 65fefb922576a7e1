# The report tools: the series and figure files (unit), usv-report on a stack recording with
# the page opened in headless Chromium, and the campaign report (integration).
usv_test(test_report_series SOURCES test_mission_series.cpp test_plot_and_campaign.cpp
         DEPS usv_report_mission usv_report usv_lockstep)

find_package(ZLIB REQUIRED)
usv_test(test_report_tools SOURCES test_report_tools.cpp
         DEPS usv_stack_test_support usv_mcap ZLIB::ZLIB LABELS "integration;report" TIMEOUT 400)
add_dependencies(test_report_tools usv-stack usv-report usv-campaign)
