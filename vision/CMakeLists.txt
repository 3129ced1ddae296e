# The camera model and image types: Eigen only, so that sim/ (the renderer)
# can fill them without OpenCV and vision/ can use them without MuJoCo.
add_library(spatula_vision_types
  camera_model.cc
  sensor_noise.cc
)
add_library(spatula::vision_types ALIAS spatula_vision_types)
target_include_directories(spatula_vision_types PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spatula_vision_types PUBLIC Eigen3::Eigen spatula::common)

# Burger detection from an image and a camera model (OpenCV; no MuJoCo).
add_library(spatula_vision
  burger_detector.cc
  overlay.cc
)
add_library(spatula::vision ALIAS spatula_vision)
target_include_directories(spatula_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spatula_vision
  PUBLIC spatula::vision_types Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc)
