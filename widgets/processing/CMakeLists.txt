auvmag_widgets_library(processing
  SOURCES
    ProcessOptionsWidget.cpp ProcessOptionsWidget.hpp
    CleaningSettingsBox.cpp CleaningSettingsBox.hpp
    MaskListWidget.cpp MaskListWidget.hpp
    RangeMaskDialog.cpp RangeMaskDialog.hpp)
