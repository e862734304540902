# The call-trace wrapper's cost per GL call, against a direct call in the same run.
if(TARGET glgrade_rt_trace)
  add_executable(bench_trace_wrap bench_trace_wrap.cpp)
  target_link_libraries(bench_trace_wrap PRIVATE glgrade_rt_trace)
endif()
