# copy_with(SOURCE KEY VALUE TARGET): writes TARGET, the mission file SOURCE with its line `KEY = ...` set to
# `KEY = VALUE` (the first key of that name; a comment after the value stays); an error when SOURCE has no
# such line. The variants of shipped missions that tests fly (tests/hil, tests/host/gaingen).
function(copy_with source key value target)
  file(READ "${source}" text)
  string(REGEX REPLACE "\n${key} = [^\n#]*" "\n${key} = ${value}   " edited "${text}")
  if(edited STREQUAL text)
    message(FATAL_ERROR "${source}: no line ${key} = ... to replace")
  endif()
  file(WRITE "${target}" "${edited}")
endfunction()
