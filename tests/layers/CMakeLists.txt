# Each layer includes only the layers below it (model < document < charts < widgets < app): a test reads
# every #include of every source and fails on one that runs the other way. Qt's module headers are told
# apart by the folder they are installed in, so that <QWidget> in ui/document fails as <QtWidgets/…> does.
get_target_property(ascent_widgets_includes Qt6::Widgets INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(ascent_charts_includes Qt6::Charts INTERFACE_INCLUDE_DIRECTORIES)
set(ascent_layer_args
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  "-DWIDGETS_INCLUDES=${ascent_widgets_includes}"
  "-DCHARTS_INCLUDES=${ascent_charts_includes}")
add_test(NAME layers_include_downward
  COMMAND ${CMAKE_COMMAND} ${ascent_layer_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# The check itself fails on a document file that includes a widget, and on a chart that includes the editor.
add_test(NAME layers_refuse_document_widget
  COMMAND ${CMAKE_COMMAND} ${ascent_layer_args} -DPROBE=document:${CMAKE_CURRENT_SOURCE_DIR}/probes/document_widget.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME layers_refuse_chart_editor
  COMMAND ${CMAKE_COMMAND} ${ascent_layer_args} -DPROBE=charts:${CMAKE_CURRENT_SOURCE_DIR}/probes/chart_editor.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layers_refuse_document_widget layers_refuse_chart_editor PROPERTIES WILL_FAIL TRUE)
