# Warnings as errors for our own targets only: generated IDL code is compiled
# without it, because we do not control what fastddsgen writes.
function(ddsbot_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wnull-dereference -Werror)
endfunction()
