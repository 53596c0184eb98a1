// Reasons on the wire are UTF-8 whatever they quote: a raw byte of a file
// in a CommandResult made the whole message unparsable for the client.
#include <gtest/gtest.h>

#include "coxswain.pb.h"
#include "wire/framing.h"
#include "wire/utf8.h"

namespace cox::wire {
namespace {

TEST(Utf8Safe, KeepsWellFormedTextAndReplacesEachBadByte) {
  EXPECT_EQ(Utf8Safe("wind 20 kn"), "wind 20 kn");
  EXPECT_EQ(Utf8Safe("\xc3\xa5sa \xe2\x80\x94 \xf0\x9f\x9a\xa4"), "\xc3\xa5sa \xe2\x80\x94 \xf0\x9f\x9a\xa4");
  EXPECT_EQ(Utf8Safe("a\xff" "b"), "a\xef\xbf\xbd" "b");
  EXPECT_EQ(Utf8Safe("\xc3"), "\xef\xbf\xbd");                 // cut short
  EXPECT_EQ(Utf8Safe("\xc0\xaf"), "\xef\xbf\xbd\xef\xbf\xbd");  // overlong '/'
  EXPECT_EQ(Utf8Safe("\xed\xa0\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");  // a surrogate
  EXPECT_EQ(Utf8Safe("\xf4\x90\x80\x80").substr(0, 3), "\xef\xbf\xbd");      // past U+10FFFF
}

TEST(Utf8Safe, AnErrorQuotingRawBytesStillParsesOnTheClient) {
  const ServerMessage m = MakeError(ERROR_INVALID, "boats[0].name: '\xff\xfe' is not valid");
  const std::string frame = EncodeMessage(m);
  ServerMessage back;
  std::string why;
  ASSERT_TRUE(ParseServerMessage(std::string_view(frame).substr(kFrameHeaderBytes), &back, &why)) << why;
  EXPECT_EQ(back.error().reason(), "boats[0].name: '\xef\xbf\xbd\xef\xbf\xbd' is not valid");
}

}  // namespace
}  // namespace cox::wire
