// GDAL for the map readers (internal): registration once per process, and a scope in which
// GDAL's messages are kept for our own error text instead of being printed on stderr.
#pragma once

#include <cpl_error.h>
#include <gdal_priv.h>

#include <string>

namespace sharksim::detail {

// GDALAllRegister, once, from whichever thread reads a layer first.
void ensureGdalRegistered();

// GDALOpenEx of a vector file, read-only; null when GDAL cannot (the reason is in the caller's
// GdalMessages).
GDALDatasetUniquePtr openVectorDataset(const std::string& path);

// While alive, GDAL's errors and warnings on this thread go here rather than to stderr (GDAL's
// handler stack is per thread, so readers on other threads keep their own).
class GdalMessages {
 public:
  GdalMessages();
  ~GdalMessages();
  GdalMessages(const GdalMessages&) = delete;
  GdalMessages& operator=(const GdalMessages&) = delete;

  // Forgets what was collected, before the next call whose own failure is wanted.
  void clear();
  bool failed() const { return !failure_.empty(); }
  // GDAL's first failure since clear(): the first message usually names the cause, the later
  // ones only what failed because of it. Falls back to the last warning, then to `otherwise`.
  std::string reason(const std::string& otherwise) const;

 private:
  static void CPL_STDCALL handle(CPLErr level, CPLErrorNum number, const char* message);
  std::string failure_;
  std::string warning_;
};

}  // namespace sharksim::detail
