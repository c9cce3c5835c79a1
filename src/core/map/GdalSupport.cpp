#include "core/map/GdalSupport.h"

#include <gdal.h>

#include <mutex>

namespace sharksim::detail {

void ensureGdalRegistered() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

GDALDatasetUniquePtr openVectorDataset(const std::string& path) {
  ensureGdalRegistered();
  return GDALDatasetUniquePtr(GDALDataset::FromHandle(
      GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, nullptr,
                 nullptr, nullptr)));
}

GdalMessages::GdalMessages() {
  CPLPushErrorHandlerEx(&GdalMessages::handle, this);
  CPLErrorReset();
}

GdalMessages::~GdalMessages() {
  CPLPopErrorHandler();
}

void GdalMessages::clear() {
  failure_.clear();
  warning_.clear();
  CPLErrorReset();
}

std::string GdalMessages::reason(const std::string& otherwise) const {
  if (!failure_.empty()) return failure_;
  if (!warning_.empty()) return warning_;
  return otherwise;
}

void CPL_STDCALL GdalMessages::handle(CPLErr level, CPLErrorNum /*number*/, const char* message) {
  auto* self = static_cast<GdalMessages*>(CPLGetErrorHandlerUserData());
  if (!self || !message) return;
  if (level == CE_Failure || level == CE_Fatal) {
    if (self->failure_.empty()) self->failure_ = message;
  } else if (level == CE_Warning) {
    self->warning_ = message;
  }
}

}  // namespace sharksim::detail
