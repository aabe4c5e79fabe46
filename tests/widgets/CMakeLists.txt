# GUI tests, one folder per concern of widgets/ and workstation/ for app/workstation: the real
# MainWindow, TrackMapView and Job under xvfb-run (GUI) or without a display.
add_subdirectory(jobs)
add_subdirectory(map)
add_subdirectory(plots)
add_subdirectory(calibration)
add_subdirectory(crossovers)
add_subdirectory(targets)
add_subdirectory(workstation)

# widgets/render: the QA report's figure primitives and PDF pages (offscreen).
auvmag_add_test(widgets/report_pdf OWN_MAIN SOURCES test_report_pdf.cpp LIBS auvmag::render)
# widgets/render: the campaign report's PDF (offscreen), read back with pdftotext, in French too.
auvmag_add_test(widgets/campaign_report_pdf OWN_MAIN SOURCES test_campaign_report_pdf.cpp LIBS auvmag::render)
add_dependencies(test_widgets_campaign_report_pdf auvmag_workstation_ui_lrelease)
