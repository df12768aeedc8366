# The reference images' one system (README.md here): the manifest and the
# folders agree. The checks themselves run where their renders are made:
# tests/offscreen (reference_image_test.cpp) and tests/cli
# (golden.default_scene_frames, through golden_test.sh here).
add_test(NAME reference.manifest_lists_every_image
         COMMAND ${LIONDANCE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_manifest.py ${CMAKE_CURRENT_SOURCE_DIR})
