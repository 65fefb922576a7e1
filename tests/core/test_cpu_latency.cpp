#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include <unistd.h>

#include "core/cpu_latency.hpp"

using usv::core::CpuLatencyRequest;

TEST(CpuLatencyRequest, HoldsTheBoundWhileItLivesAndReleasesItAfter) {
  if (::access(CpuLatencyRequest::kDevice, W_OK) != 0) {
    GTEST_SKIP() << CpuLatencyRequest::kDevice << " is not writable here (not root)";
  }
  const int before = CpuLatencyRequest::current_us();
  // A bound below any other holder's and below the kernel's default, so that it is the one
  // in effect while held.
  const int wanted = before > 3 ? 3 : 0;
  {
    const CpuLatencyRequest request(wanted);
    EXPECT_EQ(request.max_us(), wanted);
    EXPECT_EQ(CpuLatencyRequest::current_us(), wanted);
    {
      const CpuLatencyRequest looser(wanted + 100);  // the least request wins
      EXPECT_EQ(CpuLatencyRequest::current_us(), wanted);
    }
    EXPECT_EQ(CpuLatencyRequest::current_us(), wanted);
  }
  EXPECT_EQ(CpuLatencyRequest::current_us(), before);
}

TEST(CpuLatencyRequest, RefusesANegativeBound) {
  try {
    CpuLatencyRequest request(-1);
    FAIL() << "a negative bound was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(">= 0"), std::string::npos) << error.what();
  }
}
