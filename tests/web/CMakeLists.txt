# Browser tests of the viewer and the Khronos validation of animation.glb (node + web/node_modules, headless
# Debian chromium), on a real render of the paper's Figure 2 utterance.

find_program(COVERBAL_NODE node)
set(_web ${PROJECT_SOURCE_DIR}/web)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/figure2)
if(COVERBAL_NODE)
  add_test(NAME web_fixture COMMAND $<TARGET_FILE:coverbal_cli> render ${PROJECT_SOURCE_DIR}/examples/figure2.xml -o ${_out} -q)
  set_tests_properties(web_fixture PROPERTIES FIXTURES_SETUP web_outdir LABELS web)
  add_test(NAME web_glb_validator COMMAND ${COVERBAL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_glb.mjs ${_web} ${_out}/animation.glb)
  add_test(NAME web_viewer COMMAND ${COVERBAL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.mjs
    --web ${_web} --coverbal $<TARGET_FILE:coverbal_cli> --outdir ${_out} --chromium /usr/bin/chromium
    --screenshots ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  add_test(NAME web_bvh_three COMMAND ${COVERBAL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/bvh_three.mjs ${_web}
    ${_out}/animation.bvh ${_out}/timeline.json)
  set_tests_properties(web_glb_validator web_viewer web_bvh_three PROPERTIES FIXTURES_REQUIRED web_outdir LABELS web
    TIMEOUT 120)
else()
  message(WARNING "coverbal: node not found; the browser tests are not registered")
endif()
if(COVERBAL_NODE)
  # coverbal serve's live page: a block sent through the page, the avatar moving.
  add_test(NAME web_live COMMAND ${COVERBAL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/live_test.mjs
    --web ${_web} --coverbal $<TARGET_FILE:coverbal_cli> --chromium /usr/bin/chromium
    --screenshots ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties(web_live PROPERTIES LABELS web TIMEOUT 120)
endif()
