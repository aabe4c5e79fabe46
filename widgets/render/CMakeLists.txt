# auvmag::render: pictures drawn with QPainter on any paint device, without a widget: the QA
# report's PDF and its figures, and the axis ticks the plots share. Qt GUI only, so the CLI's
# `report` verb links no Qt Widgets (tests/app: cli/links_no_qt_widgets checks it).
add_library(auvmag_render STATIC
  AxisTicks.cpp AxisTicks.hpp
  FitWords.cpp FitWords.hpp
  SeriesPalette.cpp SeriesPalette.hpp
  ReportFigures.cpp ReportFigures.hpp
  ReportPdf.cpp ReportPdf.hpp
  ReportPage.cpp ReportPage.hpp
  ReportSummaryRows.cpp ReportSummaryRows.hpp
  ReportChapters.hpp
  ReportTitleChapter.cpp
  ReportFomChapter.cpp
  ReportParametersChapter.cpp
  ReportStabilityChapter.cpp
  ReportTablesChapter.cpp
  ReportMapChapter.cpp
  ReportChainChapter.cpp
  ReportCleaningTables.cpp
  ReportTargetChapter.cpp
  ReportTargetPanels.cpp
  ReportMapFrame.cpp ReportMapFrame.hpp
  CampaignChapters.hpp
  CampaignSummaryChapter.cpp
  CampaignTablesChapter.cpp
  CampaignMapChapter.cpp
  Translations.cpp Translations.hpp)
add_library(auvmag::render ALIAS auvmag_render)
target_include_directories(auvmag_render PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
target_compile_options(auvmag_render PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
# auvmag-report runs from ${AUVMAG_INSTALL_VERBDIR}, not from the bindir the workstation is in.
file(RELATIVE_PATH auvmag_prefix_from_verb_dir "${CMAKE_INSTALL_PREFIX}/${AUVMAG_INSTALL_VERBDIR}"
     "${CMAKE_INSTALL_PREFIX}")
target_compile_definitions(auvmag_render PRIVATE
  AUVMAG_BUILD_TRANSLATIONS_DIR="${PROJECT_BINARY_DIR}/translations"
  AUVMAG_PREFIX_FROM_VERB_DIR="${auvmag_prefix_from_verb_dir}")
target_link_libraries(auvmag_render PUBLIC auvmag::core Qt6::Gui)
