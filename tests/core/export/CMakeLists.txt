auvmag_add_test(export/geotiff SOURCES test_geotiff.cpp
  LIBS auvmag::export GDAL::GDAL nlohmann_json::nlohmann_json)
auvmag_add_test(export/geopackage SOURCES test_geopackage.cpp LIBS auvmag::export GDAL::GDAL)
