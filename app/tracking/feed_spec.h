#pragma once
// Where a feed of tracked-object updates comes from and in which format, from --feed:
//
//   stdin                    JSON lines on standard input (ours, or Foxglove SceneUpdate JSON)
//   udp:[ADDR:]PORT          JSON lines in UDP datagrams (one or several lines per datagram)
//   osi+udp:[ADDR:]PORT      ASAM OSI GroundTruth or SensorView, one message per datagram or
//                            in esmini's numbered chunks
//   file:PATH                a replay: JSON lines (with "t", or as --record-feed wrote them),
//                            or an OSI trace when PATH ends in .osi
//
// An OSI feed may end in options, ",axes=-z-x+y" and ",message=auto|groundtruth|sensorview"
// (osi/osi_options.h): osi+udp:48198,axes=+x-z+y or file:run.osi,message=sensorview. A trace
// named by OSI's convention (20210818T150542Z_sv_3.1.2_3.0.0_1523_highway.osi) gets its
// message type from the name unless message= says otherwise.
//   ws://HOST:PORT[/TOPIC]   a Foxglove WebSocket server; TOPIC (e.g. /markers) picks one
//                            channel, else every foxglove.SceneUpdate channel in JSON
//
// Listeners bind to 127.0.0.1 unless ADDR names another local address (0.0.0.0 for all).

#include "app/tracking/osi/osi_message.h"

#include <string>

namespace cliphud {

struct FeedSpec {
    enum class Source { Stream, Udp, File, WebSocket };
    enum class Format { Json, Osi };
    Source source = Source::Stream;
    Format format = Format::Json;
    int fd = 0;                        // Stream: the descriptor to read (0: standard input)
    std::string address = "127.0.0.1"; // Udp: the local address to bind; WebSocket: the host
    int port = 0;      // Udp: 1..65535, or 0 for any free port (tests; see FeedReader::port())
    std::string path;  // File
    std::string topic; // WebSocket: "" for every SceneUpdate channel
    OsiOptions osi;    // Format::Osi
    // "stdin", "fd 5", "udp:9000", "osi+udp:9000", "file:run.jsonl", "ws://127.0.0.1:8765/x"
    std::string name() const;
};

// One of the forms above, from --feed. Throws UsageError naming --feed and the forms.
FeedSpec parseFeedSpec(const std::string& text);

} // namespace cliphud
