# Runs one libFuzzer target for a bounded time (the `fuzz` ctests; docs/fuzzing.md).
#   cmake -DFUZZER=exe -DSEEDS=dir -DDICT=file -DWORK=dir -DSECONDS=n -P run_fuzzer.cmake
# The seed corpus is copied into WORK/corpus first, so that the source tree is never written;
# crash, leak and timeout inputs land in WORK/artifacts/. Fails when the fuzzer finds one.
foreach(v FUZZER SEEDS WORK SECONDS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${v}=... is missing")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK}/corpus)
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(GLOB seeds ${SEEDS}/*)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
set(args -max_total_time=${SECONDS} -timeout=300 -rss_limit_mb=2560 -max_len=16384
         -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/)
if(DEFINED DICT AND EXISTS ${DICT})
  list(APPEND args -dict=${DICT})
endif()
execute_process(COMMAND ${FUZZER} ${args} ${WORK}/corpus RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(GLOB found ${WORK}/artifacts/*)
  message(FATAL_ERROR "${FUZZER} failed (${rc}); inputs: ${found}")
endif()
