// libFuzzer: an IEC 61162-450 datagram (libs/nmea): header, lines, TAG blocks, sentences, as
// the gateway takes them (each line on its own, a bad one does not stop the others).
#include "fuzz_support.h"
#include "sas/nmea/decode.h"
#include "sas/nmea/iec61162_450.h"
#include "sas/nmea/nav_merger.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sas::fuzz::expect_only_input_errors([&] {
    sas::nmea::NavMerger merger;
    sas::nmea::TimeNs time = 0;
    for (std::string_view line : sas::nmea::split_datagram(sas::fuzz::as_text(data, size))) {
      sas::fuzz::expect_only_input_errors([&] {
        const sas::nmea::TaggedLine tagged = sas::nmea::parse_tagged_line(line, time % 2 == 0);
        const sas::nmea::Sentence sentence = sas::nmea::parse_sentence(tagged.sentence);
        if (const auto decoded = sas::nmea::decode(sentence)) {
          merger.add(*decoded, sentence.address(), ++time);
        }
      });
      merger.take(time);
    }
  });
  return 0;
}
