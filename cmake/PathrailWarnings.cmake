# pathrail_set_warnings(target): the warning set every pathrail target builds clean with.
function(pathrail_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(PATHRAIL_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# pathrail_set_determinism(target): no fused multiply-add contraction and no fast-math, so the same
# inputs give bit-identical samples whatever the optimizer does.
function(pathrail_set_determinism target)
  target_compile_options(${target} PRIVATE -ffp-contract=off -fno-fast-math)
endfunction()
