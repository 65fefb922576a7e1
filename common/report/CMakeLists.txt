# Report building blocks: gnuplot figures (run as a child process) and the HTML page, and the
# campaign report over lockstep results.
usv_library(usv_report SOURCES plot.cpp page.cpp campaign_report.cpp DEPS usv_lockstep usv_core)
