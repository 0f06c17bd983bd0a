# The viewer's script (src/, on npm's three) is bundled by esbuild at build time and compiled into
# the library with the page template, so writing a page needs no file, network or Node at run time.
find_program(RAPIDANATOMY_NODE NAMES node nodejs)
set(esbuild "${CMAKE_SOURCE_DIR}/node_modules/esbuild/package.json")
if (NOT RAPIDANATOMY_NODE)
  message(FATAL_ERROR "RapidAnatomy: the scene page is bundled with Node.js: install nodejs and npm "
    "(`make deps` does), then configure again.")
endif ()
if (NOT EXISTS "${esbuild}" OR NOT EXISTS "${CMAKE_SOURCE_DIR}/node_modules/three/package.json"
    OR "${CMAKE_SOURCE_DIR}/package-lock.json" IS_NEWER_THAN "${CMAKE_SOURCE_DIR}/node_modules/.package-lock.json")
  message(STATUS "RapidAnatomy: npm ci (package-lock.json) for the scene page's three.js and esbuild")
  execute_process(COMMAND npm ci --no-audit --no-fund
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}" RESULT_VARIABLE npm_result)
  if (NOT npm_result EQUAL 0 OR NOT EXISTS "${esbuild}")
    message(FATAL_ERROR "RapidAnatomy: `npm ci` failed in ${CMAKE_SOURCE_DIR}; the scene page needs "
      "npm's three and esbuild (package-lock.json).")
  endif ()
endif ()

file(GLOB viewer_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.js")
set(bundle "${CMAKE_CURRENT_BINARY_DIR}/viewer.js")
add_custom_command(OUTPUT "${bundle}"
  COMMAND "${RAPIDANATOMY_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/bundle.mjs" "${bundle}"
  DEPENDS ${viewer_sources} "${CMAKE_CURRENT_SOURCE_DIR}/bundle.mjs" "${CMAKE_SOURCE_DIR}/package-lock.json"
  WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}"
  COMMENT "Bundling the scene page's viewer (esbuild)")
set(page_header "${CMAKE_CURRENT_BINARY_DIR}/vtkRAScenePageTemplate.h")
add_custom_command(OUTPUT "${page_header}"
  COMMAND "${CMAKE_COMMAND}" "-DPAGE=${CMAKE_CURRENT_SOURCE_DIR}/page.html" "-DSCRIPT=${bundle}"
    "-DOUTPUT=${page_header}" -P "${CMAKE_CURRENT_SOURCE_DIR}/EmbedPage.cmake"
  DEPENDS "${bundle}" "${CMAKE_CURRENT_SOURCE_DIR}/page.html" "${CMAKE_CURRENT_SOURCE_DIR}/EmbedPage.cmake"
  COMMENT "Compiling the scene page template in")

vtk_module_add_module(RapidAnatomy::RenderingWebViewer
  CLASSES vtkRAScenePageWriter
  PRIVATE_HEADERS "${page_header}")
vtk_module_include(RapidAnatomy::RenderingWebViewer PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
