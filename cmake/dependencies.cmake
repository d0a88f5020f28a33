# All dependencies come from Debian packages; deploy/install-deps.sh installs them.
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# The daemons' Prometheus endpoint (server/metrics_exporter.hpp).
find_package(prometheus-cpp CONFIG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# The window test and the coherence bench's screen grabber read the X server's pixels.
pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)
pkg_check_modules(XEXT REQUIRED IMPORTED_TARGET xext)
# aquapoold tells systemd when it is ready and that it is alive (sd_notify).
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(GTest REQUIRED)
# The lit-object scene: HDR panoramas (OpenEXR; .hdr through stb) and meshes (assimp).
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
# Optional: the Cyclone DDS transport (docs/DDS.md), built only where cyclonedds-dev
# and idlc (cyclonedds-tools) are installed.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  message(STATUS "Cyclone DDS ${CycloneDDS_VERSION}: building the DDS transport")
else()
  message(STATUS "Cyclone DDS not found: building without the DDS transport")
endif()
# Optional: the baselines of aquapool-bench compare (docs/COMPARE.md), Redis pub/sub
# through hiredis (libhiredis-dev) and ZeroMQ (libzmq3-dev); their rows say
# "not built" where these are missing.
pkg_check_modules(HIREDIS QUIET IMPORTED_TARGET hiredis)
pkg_check_modules(LIBZMQ QUIET IMPORTED_TARGET libzmq)
foreach(baseline HIREDIS LIBZMQ)
  if(${baseline}_FOUND)
    message(STATUS "${baseline} ${${baseline}_VERSION}: building its aquapool-bench compare rows")
  else()
    message(STATUS "${baseline} not found: its aquapool-bench compare rows say \"not built\"")
  endif()
endforeach()
