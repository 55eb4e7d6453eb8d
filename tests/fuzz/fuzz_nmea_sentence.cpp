// libFuzzer: one NMEA 0183 sentence (libs/nmea): framing, checksum, talker, the decoders and
// the navigation merge. Rejections are NmeaError (an InputError).
#include "fuzz_support.h"
#include "sas/nmea/decode.h"
#include "sas/nmea/nav_merger.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sas::fuzz::expect_only_input_errors([&] {
    const sas::nmea::Sentence sentence = sas::nmea::parse_sentence(sas::fuzz::as_text(data, size));
    const auto decoded = sas::nmea::decode(sentence);
    if (!decoded) return;
    sas::nmea::NavMerger merger;
    merger.add(*decoded, sentence.address(), 1);
    merger.take(2);
  });
  return 0;
}
