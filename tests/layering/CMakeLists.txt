# The layer rule, shown by the compiler: a source compiled with one layer's include roots (its own
# and those of the layers below, engine/CMakeLists.txt) can include what is at or below its layer
# and nothing above it. Each probe is compiled with -fsyntax-only and the flags of a layer target;
# a probe that reaches up must fail with "file not found", a probe that reaches down must compile.
function(matrvo_layer_probe name target header expect)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${probe} "#include \"${header}\"\nint main() { return 0; }\n")
  set(incs "$<TARGET_PROPERTY:${target},INTERFACE_INCLUDE_DIRECTORIES>")
  add_test(NAME Layering.${name}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only "$<$<BOOL:${incs}>:-I$<JOIN:${incs},;-I>>"
            ${probe}
    COMMAND_EXPAND_LISTS)
  if(expect STREQUAL "fails")
    set_tests_properties(Layering.${name} PROPERTIES LABELS layering
      PASS_REGULAR_EXPRESSION "No such file or directory|file not found")
  else()
    set_tests_properties(Layering.${name} PROPERTIES LABELS layering)
  endif()
endfunction()

# Reaching up fails, for internal and for public headers.
matrvo_layer_probe(GeometryCannotSeeShape matrvo_geometry shape/ctmat_cover.hpp fails)
matrvo_layer_probe(GeometryCannotSeePublicShape matrvo_geometry matrvo/shape_model.hpp fails)
matrvo_layer_probe(ShapeCannotSeeSteer matrvo_shape steer/lp2d.hpp fails)
matrvo_layer_probe(ShapeCannotSeePublicSimulation matrvo_shape matrvo/simulation.hpp fails)
matrvo_layer_probe(SteerCannotSeeScenario matrvo_steer matrvo/scenario.hpp fails)
matrvo_layer_probe(ScenarioCannotSeeWorld matrvo_scenario matrvo/world.hpp fails)
matrvo_layer_probe(ScenarioCannotSeeWorldInternals matrvo_scenario world/proxy_contact.hpp fails)
# Reaching down compiles (so the probes above fail for the right reason).
matrvo_layer_probe(ShapeSeesGeometry matrvo_shape geometry/minkowski.hpp compiles)
matrvo_layer_probe(SteerSeesShape matrvo_steer shape/width_table.hpp compiles)
matrvo_layer_probe(ScenarioSeesSteer matrvo_scenario steer/lp2d.hpp compiles)
matrvo_layer_probe(WorldSeesEverything matrvo_world matrvo/matrvo.hpp compiles)
