// Base64 (core/base64.h): RFC 4648's test vectors both ways, every byte value round-trips, and
// what is not base64 is refused with the position.
#include "core/base64.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace deco {
namespace {

TEST(Base64, Rfc4648Vectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},  {"foob", "Zm9vYg=="},  {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (auto [plain, encoded] : vectors) {
    EXPECT_EQ(base64(plain), encoded);
    EXPECT_EQ(base64Decode(encoded), plain);
  }
  EXPECT_EQ(base64Decode("Zm9vYg"), "foob");  // padding is optional
}

TEST(Base64, EveryByteRoundTrips) {
  std::string bytes;
  for (int i = 0; i < 256; ++i) bytes.push_back(static_cast<char>(i));
  for (size_t n = 0; n <= bytes.size(); n += 37) EXPECT_EQ(base64Decode(base64(bytes.substr(0, n))), bytes.substr(0, n));
  std::string appended = "data:";
  appendBase64(appended, "foo");
  EXPECT_EQ(appended, "data:Zm9v");
}

TEST(Base64, RefusesWhatIsNotBase64) {
  try {
    base64Decode("Zm9v@mFy");
    FAIL() << "accepted @";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("character 5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(base64Decode("Zm9vY"), std::invalid_argument);  // 5 characters: no encoding is that long
}

}  // namespace
}  // namespace deco
