# The series of the mission report are a library, testable without gnuplot.
usv_library(usv_report_mission SOURCES mission_series.cpp mission_report.cpp
            DEPS usv_adapter usv_mcap usv_report usv_guidance)
usv_executable(usv-report SOURCES main.cpp DEPS usv_report_mission usv_cli)
