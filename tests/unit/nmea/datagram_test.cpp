// IEC 61162-450 datagrams and TAG blocks: header, line splitting, the TAG block's own checksum
// and the s: and n: parameters it must carry. TAG checksums written literally were computed
// outside the library (Python XOR): "s:GP0001,n:123" -> 17, "s:HE0001,n:124" -> 0A.
#include <gtest/gtest.h>

#include "nmea_test_support.h"
#include "sas/nmea/iec61162_450.h"
#include "sas/nmea/sentence.h"

namespace {

using namespace sas::nmea;
using namespace std::string_literals;
using sas::nmea::test::rejection;
using testing::HasSubstr;

const std::string kDatagram = "UdPbC\0"s +
                              "\\s:GP0001,n:123*17\\$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n" +
                              "\\s:HE0001,n:124*0A\\$HEHDT,274.07,T*19\r\n";

// "\\params*hh\\" + sentence (appended: GCC 12 warns falsely on "\\" + std::string).
std::string tag_block(const std::string& parameters, const std::string& sentence) {
  std::string line(1, '\\');
  line += frame_sentence(parameters).substr(1);
  line += '\\';
  line += sentence;
  return line;
}

TEST(Nmea450, DatagramSplitsIntoTaggedSentences) {
  const auto lines = split_datagram(kDatagram);
  ASSERT_EQ(lines.size(), 2U);
  const TaggedLine first = parse_tagged_line(lines[0], true);
  EXPECT_TRUE(first.tag.present);
  EXPECT_EQ(first.tag.source, "GP0001");
  EXPECT_EQ(first.tag.line_count, 123U);
  EXPECT_EQ(first.sentence, "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48");
  EXPECT_EQ(parse_sentence(first.sentence).formatter, "VTG");
  const TaggedLine second = parse_tagged_line(lines[1], true);
  EXPECT_EQ(second.tag.source, "HE0001");
  EXPECT_EQ(second.sentence, "$HEHDT,274.07,T*19");
  // The helper writes what the literal says.
  EXPECT_EQ(tagged_line("HE0001", 124, "$HEHDT,274.07,T*19"),
            "\\s:HE0001,n:124*0A\\$HEHDT,274.07,T*19\r\n");
}

TEST(Nmea450, OtherTagParameters) {
  const std::string parameters = "s:II0001,n:7,c:1700000000,d:EI0002,g:1-2-33,t:hello";
  const std::string line = tag_block(parameters, "$HEHDT,274.07,T*19");
  const TaggedLine tagged = parse_tagged_line(line, true);
  EXPECT_EQ(tagged.tag.unix_time_ms, 1'700'000'000'000);
  EXPECT_EQ(tagged.tag.destination, "EI0002");
  EXPECT_EQ(tagged.tag.grouping, "1-2-33");
  EXPECT_EQ(tagged.tag.text, "hello");
  // 13 digits are milliseconds.
  const std::string ms = tag_block("s:II0001,n:7,c:1700000000123", "$X");
  EXPECT_EQ(parse_tagged_line(ms, true).tag.unix_time_ms, 1'700'000'000'123);
  // Without a TAG block (a serial line) when not required.
  const TaggedLine bare = parse_tagged_line("$HEHDT,274.07,T*19", false);
  EXPECT_FALSE(bare.tag.present);
  EXPECT_EQ(bare.sentence, "$HEHDT,274.07,T*19");
}

TEST(Nmea450, BadHeadersAndTagBlocksAreRejected) {
  EXPECT_THAT(rejection([] { split_datagram("UdPbC,\\s:GP0001*00\\"); }, RejectionKind::kFraming),
              HasSubstr("must start with \"UdPbC\\x00\", got \"UdPbC,\""));
  EXPECT_THAT(rejection([] { split_datagram("RaUdP\0xxxx"s); }, RejectionKind::kUnsupported),
              HasSubstr("not supported"));
  EXPECT_THAT(rejection([] { split_datagram("Ud"); }, RejectionKind::kFraming),
              HasSubstr("\"Ud\""));
  EXPECT_THAT(rejection([] { parse_tagged_line("\\s:GP0001,n:123*18\\$HEHDT,274.07,T*19", true); },
                        RejectionKind::kChecksum),
              HasSubstr("TAG block: checksum *18 does not match the computed *17"));
  EXPECT_THAT(rejection([] { parse_tagged_line("\\s:GP0001,n:123\\$HEHDT,274.07,T*19", true); },
                        RejectionKind::kChecksum),
              HasSubstr("checksum \"*hh\" missing"));
  EXPECT_THAT(rejection([] { parse_tagged_line("\\s:GP0001,n:123*17$HEHDT", true); },
                        RejectionKind::kFraming),
              HasSubstr("no closing '\\'"));
  EXPECT_THAT(
      rejection([] { parse_tagged_line("$HEHDT,274.07,T*19", true); }, RejectionKind::kFraming),
      HasSubstr("line without a TAG block"));
  const auto tag = [](const std::string& parameters) {
    return tag_block(parameters, "$HEHDT,274.07,T*19");
  };
  EXPECT_THAT(rejection([&] { parse_tagged_line(tag("s:GP0001"), true); }, RejectionKind::kField),
              HasSubstr("must carry s: and n:, got s:\"GP0001\" n:missing"));
  EXPECT_THAT(
      rejection([&] { parse_tagged_line(tag("s:GP0001,n:0"), true); }, RejectionKind::kField),
      HasSubstr("TAG block n: must be an integer in [1, 999], got \"0\""));
  EXPECT_THAT(
      rejection([&] { parse_tagged_line(tag("s:GP0001,n:1x"), true); }, RejectionKind::kField),
      HasSubstr("got \"1x\""));
  EXPECT_THAT(
      rejection([&] { parse_tagged_line(tag("s:GP0001,n:1,q:5"), true); }, RejectionKind::kField),
      HasSubstr("unknown parameter code \"q\""));
  EXPECT_THAT(
      rejection([&] { parse_tagged_line(tag("s:GP0001,nope"), true); }, RejectionKind::kFraming),
      HasSubstr("parameter must be \"c:value\", got \"nope\""));
}

TEST(Nmea450, LinesWithoutCrLfAndEmptyLines) {
  const std::string datagram = "UdPbC\0"s + "\r\n\\s:HE0001,n:124*0A\\$HEHDT,274.07,T*19";
  const auto lines = split_datagram(datagram);
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(parse_tagged_line(lines[0], true).sentence, "$HEHDT,274.07,T*19");
  EXPECT_TRUE(split_datagram("UdPbC\0"s).empty());
}

}  // namespace
