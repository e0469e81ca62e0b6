add_executable(splinepost main.cpp cli.cpp cli_args.cpp)
target_link_libraries(splinepost PRIVATE splinepost_core splinepost_ui Qt5::Core splinepost_warnings)
include(GNUInstallDirs)
install(TARGETS splinepost RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
