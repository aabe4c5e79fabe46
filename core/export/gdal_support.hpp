#pragma once
// What the GeoTIFF and GeoPackage writers share: GDAL set-up, an owning dataset handle, GDAL's
// last error as text, and the temporary-file-then-rename step that makes every write atomic
// (common/atomic_file.hpp is stream-based; GDAL writes files itself).

#include <cpl_error.h>

#include <string>

class GDALDataset;

namespace auvmag::exporting {

/// GDALAllRegister once per process (thread-safe).
void ensureGdalRegistered();

/// GDAL's last error message, or "unknown GDAL error".
std::string lastGdalError();

/// While alive, GDAL's errors are not printed to stderr: they reach the user once, through the
/// Error our writers throw with lastGdalError() or firstGdalFailure() in it.
class QuietGdalErrors {
 public:
  QuietGdalErrors();
  ~QuietGdalErrors();
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;

 private:
  friend std::string firstGdalFailure();
  static void CPL_STDCALL record(CPLErr type, CPLErrorNum number, const char* message);
  QuietGdalErrors* outer_;
  std::string first_failure_;
};

/// The first failure GDAL reported on this thread since the innermost live QuietGdalErrors was
/// made, else lastGdalError(). After a failed write the first error is the cause (SQLite's
/// "database or disk is full"), the later ones its consequences ("no such table:
/// gpkg_geometry_columns").
std::string firstGdalFailure();

/// Owns a GDALDataset; close() flushes it and reports whether GDAL failed while doing so
/// (GDALClose returns nothing in GDAL 3.6).
class GdalDataset {
 public:
  explicit GdalDataset(GDALDataset* dataset) : dataset_(dataset) {}
  ~GdalDataset();
  GdalDataset(const GdalDataset&) = delete;
  GdalDataset& operator=(const GdalDataset&) = delete;

  GDALDataset* operator->() const { return dataset_; }
  GDALDataset* get() const { return dataset_; }
  explicit operator bool() const { return dataset_ != nullptr; }
  CPLErr close();

 private:
  GDALDataset* dataset_;
};

/// "<dir>/.<name>.tmp-<pid><suffix>" beside `path` (suffix keeps the driver's extension), once
/// the stale ones of killed writers are removed. Throws Error naming path when its folder does
/// not exist.
std::string temporaryPath(const std::string& path, const std::string& suffix);
/// Renames tmp over path; throws Error naming path on failure.
void renameOver(const std::string& tmp, const std::string& path);
/// Removes the file if it exists, ignoring errors (clean-up after a failed write).
void removeQuietly(const std::string& path);

}  // namespace auvmag::exporting
