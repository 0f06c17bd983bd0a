# User-facing applications composed from the filter modules; they hold no algorithm code.
add_subdirectory(CLI)
