# The figures of a recorded run (course §3.3-3.5, 4.2), drawn by gnuplot
# (gnuplot-nox, started at run time through a pipe; nothing links against it).
add_library(ddsbot_figures STATIC
  src/gnuplot.cpp
  src/common.cpp
  src/time_figures.cpp
  src/path_figures.cpp
  src/html.cpp
  src/figures.cpp
  src/envelope.cpp
  src/sweep_figure.cpp)
add_library(ddsbot::figures ALIAS ddsbot_figures)
target_include_directories(ddsbot_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_figures PUBLIC ddsbot::recording_files ddsbot::core)
ddsbot_warnings(ddsbot_figures)
