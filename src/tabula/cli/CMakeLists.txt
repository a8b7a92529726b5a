# The command line: its commands as a library (tabula_cli, which the option-parsing fuzz target
# links too) and the tabula executable.
add_library(tabula_cli STATIC command_line.cpp errors.cpp option_checks.cpp
            solve_command.cpp plan_command.cpp clear_command.cpp generate_command.cpp)
target_include_directories(tabula_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tabula_cli PUBLIC tabula::planner tabula::viz tabula::clearing tabula::sim
                      tabula::kinematics tabula::scene tabula::common nlohmann_json::nlohmann_json CLI11::CLI11
                      PRIVATE tabula_warnings)
add_executable(tabula main.cpp)
target_link_libraries(tabula PRIVATE tabula_cli tabula_warnings)
install(TARGETS tabula RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
