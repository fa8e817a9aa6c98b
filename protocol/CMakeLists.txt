# Headers first so server and agent can build against the API; sources follow.
add_library(gaitforge_protocol INTERFACE)
target_include_directories(gaitforge_protocol INTERFACE include)
