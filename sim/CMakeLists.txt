add_library(spatula_sim
  model_loader.cc
  kitchen.cc
  egl_context.cc
  gl_driver_preload.cc
  renderer.cc
  trajectory.cc
  tracker.cc
  servo_controller.cc
  contacts.cc
  judges.cc
  perturbation.cc
  scene_look.cc
  track_and_judge.cc
  service_kitchen.cc
)
spatula_library(spatula_sim sim EXPORT_NAME sim)
target_link_libraries(spatula_sim PUBLIC mujoco::mujoco spatula::common PRIVATE ${CMAKE_DL_LIBS})
# Off-screen rendering: link EGL and GL ourselves (libmujoco looks GL up at
# run time, in the process). The renderer fills vision's camera and image
# types (Eigen only); OpenCV is used privately, to encode PNGs.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
target_link_libraries(spatula_sim
  PUBLIC spatula::vision_types
  PRIVATE OpenGL::EGL OpenGL::OpenGL opencv_core opencv_imgproc opencv_imgcodecs)
