# run_gaingen(OUT STATUS ARGS...): gaingen (${GAINGEN}) with ARGS; its stdout and stderr together in OUT, its
# exit status in STATUS. Shared by the CLI test scripts (cli_test.cmake, init_test.cmake).
function(run_gaingen out_var status_var)
  execute_process(COMMAND "${GAINGEN}" ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_var} "${out}${err}" PARENT_SCOPE)
  set(${status_var} "${status}" PARENT_SCOPE)
endfunction()
