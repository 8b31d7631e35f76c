# Every dependency is a Debian package (see README: apt-get line in .ci/setup).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)            # libglm-dev
if(UTAHGL_CONFORMANCE OR UTAHGL_TESTS)
  find_package(OpenImageIO REQUIRED)  # libopenimageio-dev
endif()
if(UTAHGL_CONFORMANCE OR UTAHGL_BENCH)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # libosmesa6-dev, reference only
endif()
if(UTAHGL_TESTS)
  find_package(GTest REQUIRED)        # libgtest-dev
endif()
if(UTAHGL_BENCH)
  find_package(benchmark REQUIRED)    # libbenchmark-dev
endif()
