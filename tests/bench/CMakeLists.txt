find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# The plots' benchmark needs Qt and a QApplication: a program of its own (below).
list(FILTER bench_sources EXCLUDE REGEX "plot_bench\\.cpp$")
if(bench_sources)
  add_executable(m3_bench ${bench_sources})
  target_link_libraries(m3_bench PRIVATE core drivers m3_session benchmark::benchmark benchmark::benchmark_main m3_warnings)
  target_compile_definitions(m3_bench PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The live plots' library choice (ui/plots/LivePlot.hpp): Qt Charts, QCustomPlot and QPainter
# side by side, offscreen.
if(TARGET m3_ui_plots_store)
  find_package(Qt6 REQUIRED COMPONENTS Widgets Charts PrintSupport)  # QCustomPlot links PrintSupport
  find_package(QCustomPlotQt6 REQUIRED)
  add_executable(m3_plot_bench plot_bench.cpp)
  target_link_libraries(m3_plot_bench PRIVATE m3_ui_plots_store Qt6::Widgets Qt6::Charts
                                              QCustomPlotQt6::QCustomPlotQt6 benchmark::benchmark m3_warnings)
endif()
