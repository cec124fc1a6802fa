# Everything a person sees, in three layers, each a library that links only the ones below it:
#   document  the scenario file, the undo-able document, reports, the worked solution, messages (QtCore/QtGui)
#   charts    the chart kinds and their rendering to PNG, SVG and CSV (Qt Charts)
#   widgets   the main window, the editor, dialogs and views (Qt Widgets)
# tests/layers checks that no include runs the other way.
add_subdirectory(document)
add_subdirectory(charts)
add_subdirectory(widgets)
