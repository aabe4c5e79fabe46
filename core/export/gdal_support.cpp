#include "export/gdal_support.hpp"

#include <gdal_priv.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace auvmag::exporting {

void ensureGdalRegistered() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

std::string lastGdalError() {
  const char* message = CPLGetLastErrorMsg();
  return message && *message ? message : "unknown GDAL error";
}

namespace {
// GDAL's handler stack is per thread, so is the writer it belongs to.
thread_local QuietGdalErrors* innermost_quiet = nullptr;
}  // namespace

QuietGdalErrors::QuietGdalErrors() : outer_(innermost_quiet) {
  innermost_quiet = this;
  CPLPushErrorHandlerEx(&QuietGdalErrors::record, this);
}

QuietGdalErrors::~QuietGdalErrors() {
  CPLPopErrorHandler();
  innermost_quiet = outer_;
}

void CPL_STDCALL QuietGdalErrors::record(CPLErr type, CPLErrorNum, const char* message) {
  auto* self = static_cast<QuietGdalErrors*>(CPLGetErrorHandlerUserData());
  if (self && type >= CE_Failure && self->first_failure_.empty() && message && *message) {
    self->first_failure_ = message;
  }
}

std::string firstGdalFailure() {
  if (innermost_quiet && !innermost_quiet->first_failure_.empty()) {
    return innermost_quiet->first_failure_;
  }
  return lastGdalError();
}

GdalDataset::~GdalDataset() { close(); }

CPLErr GdalDataset::close() {
  if (!dataset_) return CE_None;
  CPLErrorReset();
  GDALClose(dataset_);
  dataset_ = nullptr;
  return CPLGetLastErrorType() >= CE_Failure ? CE_Failure : CE_None;
}

std::string temporaryPath(const std::string& path, const std::string& suffix) {
  const std::filesystem::path target(path);
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw Error("cannot write " + path + ": no folder " + dir.string());
  }
  // GDAL's drivers need a named file, which a killed writer leaves behind.
  removeStaleTemporaries(path);
  return (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()) + suffix))
      .string();
}

void renameOver(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error("cannot write " + path + ": " + ec.message());
}

void removeQuietly(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  std::filesystem::remove(path + ".aux.xml", ignored);
}

}  // namespace auvmag::exporting
