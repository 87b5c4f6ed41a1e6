# The libFuzzer targets of fuzz/ (NAME.cpp → fuzz-NAME), for fuzz/CMakeLists.txt and the fuzz.NAME
# entries of tests/CMakeLists.txt.
set(DECO_FUZZ_TARGETS scriptal_load svg_import obj_import image_decode events_file client_message)
