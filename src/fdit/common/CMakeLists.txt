fdit_add_library(common FOLDER fdit/common
  SOURCES command_path.cpp content_hash.cpp folder_lock.cpp fresh_buffer.cpp input_error.cpp populate_pages.cpp
          input_file.cpp
          json_fields.cpp json_parse.cpp limits.cpp output_file.cpp rng.cpp signal_note.cpp
          value_text.cpp yaml_access.cpp
  PUBLIC yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(fdit_common PUBLIC FDIT_VERSION="${PROJECT_VERSION}")
