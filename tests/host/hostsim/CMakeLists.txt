# hostsim's command line, end to end.
foreach(case vallado-7-5 curtis-5-2 retrograde-quarter multi-revolution bad-input infeasible-revolutions)
  add_test(NAME hostsim.lambert_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/lambert_cli_test.py" "$<TARGET_FILE:hostsim>" ${case})
endforeach()
