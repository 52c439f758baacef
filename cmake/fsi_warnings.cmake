# fsi_set_warnings(target): the project's warning flags, applied to our own targets only.
function(fsi_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()
