auvmag_widgets_library(processing
  SOURCES
    ProcessOptionsWidget.cpp ProcessOptionsWidget.hpp
    CleaningSettingsBox.cpp CleaningSettingsBox.hpp
    LevellingSettingsBox.cpp LevellingSettingsBox.hpp
    MaskListWidget.cpp MaskListWidget.hpp
    RangeMaskDialog.cpp RangeMaskDialog.hpp)
