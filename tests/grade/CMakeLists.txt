# `rastray grade` on students with known bugs (docs/grading.md, "The known-bug suite"): one C++ program per
# classic mistake (tests/grade/students/known_bugs.cpp, the starter kit's loops with that one mistake), each run on
# tests/grade/scenes/grade_room.json (or grade_near.json, whose floor crosses the near plane) at 127x95 and graded; the test checks the main cause, the share of the wrong
# pixels attributed to it, and that the correct students get no cause at all. The Python starter kit is graded
# too, skipped (with its reason) where numpy is missing.
set(RASTRAY_STUDENT_KIT ${CMAKE_SOURCE_DIR}/examples/student)
set(GRADE_DRIVER ${CMAKE_CURRENT_SOURCE_DIR}/known_bugs.py)
set(GRADE_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/scenes/grade_room.json)  # the starter kits'
set(GRADE_WORK ${CMAKE_BINARY_DIR}/test_output/grade)
if(EXISTS /usr/bin/python3)
  set(GRADE_PYTHON /usr/bin/python3)
elseif(Python3_FOUND)
  set(GRADE_PYTHON ${Python3_EXECUTABLE})
else()
  return()
endif()

# student-name    loop      scene  expected main cause (the correct raycaster is graded on both scenes)
set(GRADE_STUDENTS
    none             raster   room  -
    none_raytrace    raytrace room  -
    none_near        raster   near  -
    y_flip           raytrace room  y_flip
    half_pixel       raytrace room  half_pixel
    no_top_left      raster   room  no_top_left
    affine           raster   room  affine
    float_depth      raster   room  float_depth
    shadow_acne      raytrace room  shadow_acne
    last_hit         raytrace room  last_hit
    no_depth_write   raster   room  no_depth_write
    no_near_clip     raster   near  no_near_clip
    back_face_culled raster   room  back_face_culled)

list(LENGTH GRADE_STUDENTS n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 4)
  math(EXPR j "${i} + 1")
  math(EXPR k "${i} + 2")
  math(EXPR m "${i} + 3")
  list(GET GRADE_STUDENTS ${i} name)
  list(GET GRADE_STUDENTS ${j} loop)
  list(GET GRADE_STUDENTS ${k} scene)
  list(GET GRADE_STUDENTS ${m} expect)
  set(bug ${name})
  if(name MATCHES "^none")
    set(bug none)
  endif()
  set(exe grade_student_${bug})
  if(NOT TARGET ${exe})
    add_executable(${exe} ${CMAKE_CURRENT_SOURCE_DIR}/students/known_bugs.cpp)
    target_include_directories(${exe} PRIVATE ${RASTRAY_STUDENT_KIT}/cpp)
    target_compile_definitions(${exe} PRIVATE STUDENT_BUG=${bug})
    set_target_properties(${exe} PROPERTIES CXX_STANDARD 17)
    add_dependencies(${exe} rastray)
  endif()
  add_test(NAME Grade.KnownBug.${name}
           COMMAND ${GRADE_PYTHON} ${GRADE_DRIVER} --rastray $<TARGET_FILE:rastray>
                   --scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/grade_${scene}.json
                   --work ${GRADE_WORK}/${name} --loop ${loop} --expect ${expect}
                   --student "$<TARGET_FILE:${exe}> ${loop} {scene} {out} --trace")
endforeach()

# The starter kits, graded as handed out: both loops of both kits must pass with no cause (the Python
# raycaster takes about 3 s of CPU at 127x95: one numpy call per pixel).
add_executable(grade_student_kit ${RASTRAY_STUDENT_KIT}/cpp/student.cpp)
set_target_properties(grade_student_kit PROPERTIES CXX_STANDARD 17)
foreach(loop raster raytrace)
  add_test(NAME Grade.StarterKit.cpp_${loop}
           COMMAND ${GRADE_PYTHON} ${GRADE_DRIVER} --rastray $<TARGET_FILE:rastray> --scene ${GRADE_SCENE}
                   --work ${GRADE_WORK}/kit_cpp_${loop} --loop ${loop} --expect -
                   --student "$<TARGET_FILE:grade_student_kit> ${loop} {scene} {out} --trace")
  add_test(NAME Grade.StarterKit.python_${loop}
           COMMAND ${GRADE_PYTHON} ${GRADE_DRIVER} --rastray $<TARGET_FILE:rastray> --scene ${GRADE_SCENE}
                   --work ${GRADE_WORK}/kit_python_${loop} --loop ${loop} --expect - --needs-numpy
                   --student "${GRADE_PYTHON} ${RASTRAY_STUDENT_KIT}/python/student.py ${loop} {scene} {out}")
  set_tests_properties(Grade.StarterKit.python_${loop} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# --run on programs that crash, hang, write garbage, a 10^9-pixel PNG header or nothing; the same as a batch with
# a correct student among them, in two shards merged (tests/grade/run_and_batch.py). About 6 s: the hanging student waits out its 1 s limit four times.
add_test(NAME Grade.RunAndBatch
         COMMAND ${GRADE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_and_batch.py --rastray $<TARGET_FILE:rastray>
                 --scene ${GRADE_SCENE} --work ${GRADE_WORK}/run_and_batch --good $<TARGET_FILE:grade_student_none>)
