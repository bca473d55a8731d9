// libFuzzer harness: the events-script parser; accepted events come back sorted by time.
#include "FuzzInput.h"
#include "abinitio/Events.h"

using namespace abinitio;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    std::string text(reinterpret_cast<const char *>(data), size), error;
    std::vector<Event> events;
    if (!ParseEvents(text, events, &error)) {
        fuzz::Check(!error.empty(), "failed without a message");
        return 0;
    }
    for (size_t i = 1; i < events.size(); i++)
        fuzz::Check(!(events[i].time < events[i - 1].time), "not sorted");
    return 0;
}
