# The camera model and image types: Eigen only, so that sim/ (the renderer)
# can fill them without OpenCV and vision/ can use them without MuJoCo.
add_library(spatula_vision_types
  camera_model.cc
  sensor_noise.cc
)
spatula_library(spatula_vision_types vision EXPORT_NAME vision_types HEADERS camera_model.h image.h sensor_noise.h)
target_link_libraries(spatula_vision_types PUBLIC Eigen3::Eigen spatula::common)

# Burger detection from an image and a camera model, and the camera's
# self-calibration against markers (OpenCV; no MuJoCo).
add_library(spatula_vision
  burger_detector.cc
  calibration_markers.cc
  overlay.cc
  warmth.cc
)
spatula_library(spatula_vision vision EXPORT_NAME vision HEADERS burger_detector.h calibration_markers.h overlay.h warmth.h)
target_link_libraries(spatula_vision
  PUBLIC spatula::vision_types Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_calib3d opencv_aruco)

# Writes the markers' textures (sim/models/marker_<id>.png).
add_executable(make_marker_textures make_marker_textures.cc)
target_link_libraries(make_marker_textures PRIVATE spatula::vision opencv_imgcodecs)
