// Framing, checksum and talker checks of NMEA 0183 sentences. The checksums of the GGA, VTG and
// RMC sentences are the widely published textbook examples (*47, *48, *6A); the other literal
// checksums were computed outside the library (a Python XOR over the body) and written here.
#include <gtest/gtest.h>

#include "nmea_test_support.h"
#include "sas/nmea/sentence.h"
#include "sas/nmea/talkers.h"

namespace {

using namespace sas::nmea;
using sas::nmea::test::rejection;
using testing::HasSubstr;

TEST(NmeaSentence, PublishedExamplesFrameAndSplitIntoFields) {
  const Sentence gga =
      parse_sentence("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n");
  EXPECT_EQ(gga.talker, "GP");
  EXPECT_EQ(gga.formatter, "GGA");
  EXPECT_FALSE(gga.proprietary);
  ASSERT_EQ(gga.fields.size(), 14U);
  EXPECT_EQ(gga.fields[0], "123519");
  EXPECT_EQ(gga.fields[12], "");
  EXPECT_EQ(gga.fields[13], "");
  EXPECT_EQ(parse_sentence("$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48").fields.size(), 8U);
  EXPECT_EQ(parse_sentence("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6a")
                .address(),
            "GPRMC");
}

TEST(NmeaSentence, ChecksumIsTheXorOfTheBody) {
  EXPECT_EQ(nmea_checksum("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K"), 0x48);
  EXPECT_EQ(frame_sentence("HEHDT,274.07,T"), "$HEHDT,274.07,T*19");
  EXPECT_EQ(nmea_checksum(""), 0);
}

TEST(NmeaSentence, WrongOrMissingChecksumIsRejectedNamingTheSentence) {
  EXPECT_THAT(rejection([] { parse_sentence("$HEHDT,274.07,T*18"); }, RejectionKind::kChecksum),
              HasSubstr("NMEA HEHDT: checksum *18 does not match the computed *19"));
  // One changed digit of the data with the old checksum.
  EXPECT_THAT(rejection([] { parse_sentence("$HEHDT,274.08,T*19"); }, RejectionKind::kChecksum),
              HasSubstr("HEHDT: checksum *19"));
  EXPECT_THAT(rejection([] { parse_sentence("$HEHDT,274.07,T"); }, RejectionKind::kChecksum),
              HasSubstr("HEHDT: checksum \"*hh\" missing"));
  EXPECT_THAT(rejection([] { parse_sentence("$HEHDT,274.07,T*1"); }, RejectionKind::kChecksum),
              HasSubstr("two hex digits, got \"1\""));
  EXPECT_THAT(rejection([] { parse_sentence("$HEHDT,274.07,T*1G"); }, RejectionKind::kChecksum),
              HasSubstr("got \"1G\""));
}

TEST(NmeaSentence, FramingErrorsAreRejected) {
  EXPECT_THAT(rejection([] { parse_sentence(""); }, RejectionKind::kFraming),
              HasSubstr("empty sentence"));
  EXPECT_THAT(rejection([] { parse_sentence("HEHDT,274.07,T*19"); }, RejectionKind::kFraming),
              HasSubstr("starts with '$' or '!', got \"HEHDT"));
  // 83 characters with CR LF.
  const std::string long_body = "GPTXT," + std::string(71, 'A');
  EXPECT_THAT(
      rejection([&] { parse_sentence(frame_sentence(long_body)); }, RejectionKind::kFraming),
      HasSubstr("GPTXT: 83 characters with CR LF, more than the 82 allowed"));
  EXPECT_NO_THROW(parse_sentence(frame_sentence("GPTXT," + std::string(70, 'A'))));
  // A control character and a reserved one inside the body.
  EXPECT_THAT(
      rejection([] { parse_sentence(frame_sentence("HEHDT,27\x01,T")); }, RejectionKind::kFraming),
      HasSubstr("HEHDT: character \"\\x01\" is not allowed"));
  EXPECT_THAT(
      rejection([] { parse_sentence(frame_sentence("HEHDT,2$4,T")); }, RejectionKind::kFraming),
      HasSubstr("character \"$\""));
  EXPECT_THAT(
      rejection([] { parse_sentence(frame_sentence("HEHD,274.07,T")); }, RejectionKind::kFraming),
      HasSubstr("2-character talker and a 3-character formatter, got \"HEHD\""));
  EXPECT_THAT(
      rejection([] { parse_sentence(frame_sentence("hehdt,274.07,T")); }, RejectionKind::kFraming),
      HasSubstr("upper-case letters and digits, got \"hehdt\""));
  EXPECT_THAT(rejection([] { parse_sentence(frame_sentence("PWA,1")); }, RejectionKind::kFraming),
              HasSubstr("proprietary address"));
}

TEST(NmeaSentence, UnknownTalkerIsRejected) {
  EXPECT_THAT(
      rejection([] { parse_sentence(frame_sentence("ZZHDT,274.07,T")); }, RejectionKind::kTalker),
      HasSubstr("NMEA ZZHDT: unknown talker \"ZZ\""));
  EXPECT_TRUE(is_known_talker("HE"));
  EXPECT_TRUE(is_known_talker("GN"));
  EXPECT_TRUE(is_known_talker("VW"));
  EXPECT_TRUE(is_known_talker("U7"));
  EXPECT_FALSE(is_known_talker("ZZ"));
  EXPECT_FALSE(is_known_talker("UA"));
  EXPECT_FALSE(is_known_talker("H"));
  EXPECT_FALSE(is_known_talker("HEX"));
}

TEST(NmeaSentence, ProprietaryAndEncapsulatedSentences) {
  const Sentence pwam = parse_sentence(frame_sentence("PWAM,4.5,8.2"));
  EXPECT_TRUE(pwam.proprietary);
  EXPECT_EQ(pwam.talker, "");
  EXPECT_EQ(pwam.address(), "PWAM");
  EXPECT_EQ(pwam.fields.size(), 2U);
  const Sentence vdm =
      parse_sentence(frame_sentence("AIVDM,1,1,,A,13aG?P0P00PD;88MD5MTDww@2<0L,0", '!'));
  EXPECT_EQ(vdm.start, '!');
  EXPECT_EQ(vdm.address(), "AIVDM");
  // Line ends: CR LF, LF only, CR only, none.
  for (const char* end : {"\r\n", "\n", "\r", ""}) {
    EXPECT_EQ(parse_sentence(std::string("$HEHDT,274.07,T*19") + end).fields[0], "274.07");
  }
}

}  // namespace
