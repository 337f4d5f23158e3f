# Numeric inverse kinematics for any serial chain (Levenberg-Marquardt + NLopt SLSQP).
find_package(NLopt REQUIRED)

target_sources(tracepick PRIVATE
  numeric_ik_result.cc
  numeric_ik_solver.cc)

# nlopt.hpp stays out of the public headers, so PRIVATE; as a static library tracepick still
# names NLopt as a link dependency, and tracepickConfig.cmake finds it for consumers. On Debian
# find_package(NLopt) finds the C library's package (NLopt::nlopt); nlopt.hpp is header-only
# over it.
if(TARGET NLopt::nlopt)
  target_link_libraries(tracepick PRIVATE NLopt::nlopt)
else()
  target_link_libraries(tracepick PRIVATE NLopt::nlopt_cxx)
endif()
