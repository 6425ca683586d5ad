// Shield-Bot firmware: Arduino Uno + XBee shield (API mode, hardware serial) + two Parallax
// continuous-rotation servos (left on pin 13, right on pin 12, as in Parallax's Shield-Bot guide).
//
// All decisions live in the headers shared with the host (one test suite covers both):
//   swarm/codecs/xbee_core.hpp        XBee API frames, escaping, 0x90 in / 0x10 out
//   swarm/codecs/robot_protocol.hpp   the command protocol (docs/devices.md)
//   swarm/devices/robot_behaviour.hpp what the robot does with commands, deadman included
// This file only moves bytes between the serial port and those, and turns wheel speeds into servo
// pulses. Build: deploy/firmware/build.sh.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "swarm/codecs/robot_protocol.hpp"
#include "swarm/codecs/xbee_core.hpp"
#include "swarm/devices/robot_behaviour.hpp"

#ifndef SHIELDBOT_API_MODE
#define SHIELDBOT_API_MODE 2  // the XBee's AP setting: 1 or 2 (escaped)
#endif
#ifndef SHIELDBOT_BAUD
#define SHIELDBOT_BAUD 9600
#endif

namespace xbee = swarm::codecs::xbee;
namespace robot = swarm::codecs::robot;

namespace {

const xbee::ApiMode kApiMode = SHIELDBOT_API_MODE == 2 ? xbee::ApiMode::kEscaped : xbee::ApiMode::kUnescaped;
const uint16_t kTickMs = 10;

// Servo calibration: pulse width (us) = 1500 + direction * speed / kFullSpeedMmS * kRangeUs.
// Parallax continuous-rotation servos reach full speed (~150 mm/s on Shield-Bot wheels) near
// +-200 us; calibrate kStopUs per robot if a wheel creeps at "stop".
const float kFullSpeedMmS = 150.0f;
const int kStopUs = 1500;
const int kRangeUs = 200;

// Timer1 pulse generator: prescaler 8 at 16 MHz = 0.5 us per tick, 20 ms frame = 40000 ticks.
// Phase 0 raises the left pin for its pulse, phase 1 the right pin, phase 2 waits out the frame.
volatile uint16_t g_left_ticks = kStopUs * 2;
volatile uint16_t g_right_ticks = kStopUs * 2;
const uint16_t kFrameTicks = 40000;

swarm::devices::RobotBehaviour g_behaviour(swarm::devices::shieldbot_behaviour_config());
xbee::FrameParser<100> g_parser(kApiMode);
uint64_t g_host64 = 0;  // whoever sent the last command gets the status replies
bool g_have_host = false;
uint16_t g_last_tick_ms = 0;

uint16_t pulse_ticks(float speed_mm_s, int direction) {
  float f = speed_mm_s / kFullSpeedMmS;
  if (f > 1.0f) f = 1.0f;
  if (f < -1.0f) f = -1.0f;
  const int us = kStopUs + static_cast<int>(direction * f * kRangeUs);
  return static_cast<uint16_t>(us * 2);
}

void apply_wheels() {
  const swarm::devices::RobotBehaviour::Wheels& w = g_behaviour.wheels();
  const uint16_t left = pulse_ticks(w.left_mm_s, +1);    // left servo: more us = forward
  const uint16_t right = pulse_ticks(w.right_mm_s, -1);  // right servo is mirrored
  noInterrupts();
  g_left_ticks = left;
  g_right_ticks = right;
  interrupts();
}

void send_status() {
  if (!g_have_host) return;
  const robot::Message m = g_behaviour.status_message();
  uint8_t payload[robot::kMaxMessageBytes];
  const size_t n = robot::encode_message(m, payload, sizeof(payload));
  uint8_t frame_data[xbee::kTransmitRequestHeaderBytes + robot::kMaxMessageBytes];
  // Frame id 0: the module sends no 0x8B back to us; the host notices a missing status itself.
  const size_t fd = xbee::build_transmit_request(0, g_host64, xbee::kUnknownAddress16, 0, 0, payload, n,
                                                 frame_data, sizeof(frame_data));
  uint8_t wire[xbee::kTransmitRequestHeaderBytes * 2 + robot::kMaxMessageBytes * 2 + 8];
  const size_t len = xbee::encode_frame(frame_data, fd, kApiMode, wire, sizeof(wire));
  if (len > 0) Serial.write(wire, len);
}

}  // namespace

ISR(TIMER1_COMPA_vect) {
  static uint8_t phase = 0;
  switch (phase) {
    case 0:
      PORTB |= _BV(PB5);  // pin 13 (left) high
      OCR1A = g_left_ticks;
      phase = 1;
      break;
    case 1:
      PORTB &= ~_BV(PB5);
      PORTB |= _BV(PB4);  // pin 12 (right) high
      OCR1A = g_right_ticks;
      phase = 2;
      break;
    default:
      PORTB &= ~_BV(PB4);
      OCR1A = kFrameTicks - g_left_ticks - g_right_ticks;
      phase = 0;
      break;
  }
}

void setup() {
  pinMode(13, OUTPUT);
  pinMode(12, OUTPUT);
  digitalWrite(13, LOW);
  digitalWrite(12, LOW);
  Serial.begin(SHIELDBOT_BAUD);
  noInterrupts();
  TCCR1A = 0;
  TCCR1B = _BV(WGM12) | _BV(CS11);  // CTC on OCR1A, prescaler 8
  TCNT1 = 0;
  OCR1A = kFrameTicks / 2;
  TIMSK1 = _BV(OCIE1A);
  interrupts();
  g_last_tick_ms = static_cast<uint16_t>(millis());
}

void loop() {
  while (Serial.available() > 0) {
    if (!g_parser.feed(static_cast<uint8_t>(Serial.read()))) continue;
    xbee::ReceivePacketView rx;
    if (!xbee::parse_receive_packet(g_parser.data(), g_parser.size(), &rx)) continue;
    const bool wants_reply = g_behaviour.on_payload(rx.payload, rx.payload_size, millis());
    if (g_behaviour.commands_received() > 0 || wants_reply) {
      g_host64 = rx.source64;
      g_have_host = true;
    }
    apply_wheels();
    if (wants_reply) send_status();
  }
  const uint32_t now = millis();
  if (static_cast<uint16_t>(static_cast<uint16_t>(now) - g_last_tick_ms) >= kTickMs) {
    g_last_tick_ms = static_cast<uint16_t>(now);
    if (g_behaviour.tick(now)) send_status();  // the deadman stopped us: tell the host
    apply_wheels();
  }
}
