add_executable(tabula main.cpp solve_command.cpp plan_command.cpp clear_command.cpp generate_command.cpp)
target_link_libraries(tabula PRIVATE tabula::planner tabula::viz tabula::clearing tabula::sim tabula::kinematics tabula::scene tabula::common nlohmann_json::nlohmann_json CLI11::CLI11
                      tabula_warnings)
install(TARGETS tabula RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
