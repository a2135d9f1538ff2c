# Warnings for every project target; -Werror only when SLAMMOT_WERROR is on (CI).
option(SLAMMOT_WERROR "Treat warnings as errors" OFF)

function(slammot_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(SLAMMOT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
