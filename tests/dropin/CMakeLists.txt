# dropin.osmesa: an unmodified OSMesa program runs on utahgl through <build>/dropin.
add_executable(dropin-program-mesa program.c)      # Mesa's headers and libOSMesa
target_link_libraries(dropin-program-mesa PRIVATE PkgConfig::OSMESA m)
add_executable(dropin-program-utahgl program.c)    # utahgl's headers and library
target_include_directories(dropin-program-utahgl BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(dropin-program-utahgl PRIVATE utahgl m)
add_test(NAME dropin.osmesa
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:dropin-program-mesa>
                 $<TARGET_FILE:dropin-program-utahgl> ${PROJECT_BINARY_DIR}/dropin)
set_tests_properties(dropin.osmesa PROPERTIES LABELS dropin)
