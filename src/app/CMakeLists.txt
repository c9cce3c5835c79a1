# The desktop application: a thin Qt shell over the core (data, QC) and the render library.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Charts Svg Concurrent)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionStyle)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTOUIC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)

# Everything but main() in a library, so the GUI tests build the same window.
add_library(sharksim_app STATIC
  AboutText.cpp
  AtomicSave.cpp
  AppSettings.cpp
  DialogInput.cpp
  Exports.cpp
  GlSetup.cpp
  KinematicsPlots.cpp
  KinematicsStepDialog.cpp
  KinematicsPlotsExport.cpp
  BackgroundTask.h
  MainWindow.cpp
  MainWindowActions.cpp
  MainWindowExports.cpp
  MainWindowLayers.cpp
  MainWindowSession.cpp
  MainWindowView.cpp
  PlaybackBar.cpp
  PlaybackView.cpp
  PlotTimeAxis.cpp
  QcTableFit.cpp
  QcTableModel.cpp
  RecentFiles.cpp
  SessionUpdate.cpp
  SettingsDialog.cpp
  TrackSession.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
target_include_directories(sharksim_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sharksim_app PUBLIC sharksim_render Qt5::Widgets Qt5::Charts Qt5::Svg
                                           Qt5::Concurrent
                                           ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS sharksim_app MODULES ${VTK_LIBRARIES})

add_executable(sharksim main.cpp)
target_link_libraries(sharksim PRIVATE sharksim_app)

include(GNUInstallDirs)
install(TARGETS sharksim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/sharksim.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/sharksim.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/sharksim-256.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps RENAME sharksim.png)
install(FILES ${PROJECT_SOURCE_DIR}/resources/sharksim-64.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/64x64/apps RENAME sharksim.png)
