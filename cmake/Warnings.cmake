# Our code builds with -Wall -Wextra and zero warnings; third-party headers are included as
# system headers (pkg-config/imported targets) so their warnings do not count.
function(singletrack_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null
                                           -Wnon-virtual-dtor -Wold-style-cast)
endfunction()
