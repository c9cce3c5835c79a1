# The render library: VTK scenes of tracks, offscreen screenshots. VTK, no Qt.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 InteractionStyle
  RenderingAnnotation RenderingFreeType IOImage FiltersSources RenderingContextOpenGL2
  IOOggTheora  # vtkOggTheoraWriter: VideoEncoder's .ogv output, no ffmpeg needed
  IOGeometry  # vtkGLTFDocumentLoader: GltfSharkLoader
  FiltersGeneral  # vtkContourTriangulator: filled land and areas with holes (MapLayerActors)
  RenderingLabel)  # vtkLabeledDataMapper: the labels of stations and other points

file(GLOB SHARKSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sharksim_render STATIC ${SHARKSIM_RENDER_SOURCES})
find_package(X11 REQUIRED)  # RenderDisplay.cpp connects before VTK would abort on a refusal
target_link_libraries(sharksim_render PUBLIC sharksim_core sharksim_map ${VTK_LIBRARIES}
                                      PRIVATE nlohmann_json::nlohmann_json X11::X11)
vtk_module_autoinit(TARGETS sharksim_render MODULES ${VTK_LIBRARIES})
