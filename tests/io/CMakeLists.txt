# SPDX-License-Identifier: MIT
# gouge::io: scene reading (types, ranges, overrides, unknown keys), atomic outputs, the scene readers and codecs,
# the fit tables and run files, the LAMMPS deck directories, the resolved scene of `gouge show`, a running
# shear's files and progress line, and the slider's and the runs' outputs.
add_executable(test_io
  test_config.cpp test_output.cpp test_slider_scene.cpp test_dem_scene.cpp test_campaign.cpp test_sweep.cpp
  test_fit_inputs.cpp test_sweep_run.cpp test_fit_sweep.cpp test_fit_layers.cpp test_campaign_run.cpp
  test_lammps_export.cpp test_scene_show.cpp test_appended_output.cpp test_run_progress.cpp
  test_slider_outputs.cpp test_run_outputs.cpp)
target_link_libraries(test_io PRIVATE gouge::io gouge_test_main gouge_warnings)
target_link_libraries(test_io PRIVATE ZLIB::ZLIB)  # the CRC-32 a resumed file is checked by
catch_discover_tests(test_io TEST_PREFIX "io: " PROPERTIES LABELS fast)
