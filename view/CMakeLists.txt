# gaitforge_view: the viewer's HTTP/WebSocket server and sources; gaitforge-view: the program.
set(web_files index.html style.css viewer.js)
set(embed_inputs)
set(web_paths)
foreach(file ${web_files})
  string(MAKE_C_IDENTIFIER "${file}" id)
  string(REPLACE "_" ";" words "${id}")
  set(name "k")
  foreach(word ${words})
    string(SUBSTRING "${word}" 0 1 first)
    string(TOUPPER "${first}" first)
    string(SUBSTRING "${word}" 1 -1 rest)
    string(APPEND name "${first}${rest}")
  endforeach()
  list(APPEND embed_inputs "${name}=${CMAKE_CURRENT_SOURCE_DIR}/web/${file}")
  list(APPEND web_paths "${CMAKE_CURRENT_SOURCE_DIR}/web/${file}")
endforeach()
list(JOIN embed_inputs "|" embed_inputs)  # one argument: add_custom_command splits lists
set(web_header ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.hpp)
add_custom_command(
  OUTPUT ${web_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${web_header} -DNAMESPACE=gaitforge::view::web "-DINPUTS=${embed_inputs}"
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${web_paths} ${CMAKE_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the viewer's page"
  VERBATIM)

add_library(gaitforge_view STATIC
  src/http_session.cpp
  src/fitness_terms.cpp
  src/listener.cpp
  src/live_source.cpp
  src/log_player.cpp
  src/page_messages.cpp
  src/run_listing.cpp
  src/shared_state.cpp
  src/static_content.cpp
  src/trial_trace.cpp
  src/viewer.cpp
  src/websocket_session.cpp
  ${web_header}
)
target_include_directories(gaitforge_view PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gaitforge_view
  PUBLIC gaitforge_protocol gaitforge_nao gaitforge_error Boost::boost spdlog::spdlog fmt::fmt Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus)

add_executable(gaitforge-view app/main.cpp)
target_compile_definitions(gaitforge-view PRIVATE GAITFORGE_VERSION="${PROJECT_VERSION}")
target_link_libraries(gaitforge-view PRIVATE gaitforge_view CLI11::CLI11)
install(TARGETS gaitforge-view)
