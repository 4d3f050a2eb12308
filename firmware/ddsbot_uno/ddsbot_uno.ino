// ddsbot firmware for an Arduino Uno with a Pololu dual MC33926 motor shield
// and two Pololu 37D 50:1 gear motors with 64 CPR encoders (course section 2).
// It only wires pins, interrupts and Serial to the Arduino-free logic in
// src/: the protocol, the sampling, the command watchdog and the decoders.
//
// Pins: 4 driver enable (high); 7, 8 direction of motors 1 (left) and 2
// (right); 9, 10 their PWM (timer1, analogWrite: no timer1 interrupt here);
// 2, 3 encoder A of left and right (INT0, INT1); 5, 6 encoder B (PCINT2);
// 12 the driver's status flag nSF (low: a fault; it has switched its outputs
// off). The shield's current feedback (A0, A1) is not read. A2 is high while
// a sample is being taken and sent, so that a simulator or an oscilloscope
// can time the firmware's work per sample.
#include <avr/wdt.h>

#include "src/ddsbot_firmware.h"
#include "src/ddsbot_quadrature.h"

namespace {

const uint8_t kEnablePin = 4;
const uint8_t kDirPin[2] = {7, 8};
const uint8_t kPwmPin[2] = {9, 10};
// Encoder channels on port D: A on PD2/PD3, B on PD5/PD6.
const uint8_t kBitA[2] = {_BV(PD2), _BV(PD3)};
const uint8_t kBitB[2] = {_BV(PD5), _BV(PD6)};

const uint8_t kEncoderPins[4] = {2, 3, 5, 6};
const uint8_t kBusyPin = A2;
const uint8_t kStatusFlagPin = 12;  // nSF, PB4: open drain

ddsbot::encoder::QuadratureDecoder g_decoder[2];
ddsbot::firmware::Firmware g_firmware;
int16_t g_applied[2] = {0, 0};
bool g_encoder_inverted[2] = {false, false};

void update_wheel(uint8_t wheel, uint8_t pins, uint32_t now_us) {
  g_decoder[wheel].update((pins & kBitA[wheel]) != 0, (pins & kBitB[wheel]) != 0, now_us);
}

void on_left_a() { update_wheel(0, PIND, micros()); }
void on_right_a() { update_wheel(1, PIND, micros()); }

void apply_motor(uint8_t wheel, int16_t pwm) {
  if (pwm == g_applied[wheel]) return;
  g_applied[wheel] = pwm;
  const bool forward = (pwm >= 0) != g_firmware.motor_inverted(wheel);
  digitalWrite(kDirPin[wheel], forward ? HIGH : LOW);
  analogWrite(kPwmPin[wheel], pwm >= 0 ? pwm : -pwm);
}

void write_frame(const uint8_t* bytes, uint8_t size) {
  if (size > 0) Serial.write(bytes, size);
}

}  // namespace

// Either B channel changed (or an A pin, which INT0/INT1 handle as well: the
// decoder sees no step the second time).
ISR(PCINT2_vect) {
  const uint8_t pins = PIND;
  const uint32_t now_us = micros();
  update_wheel(0, pins, now_us);
  update_wheel(1, pins, now_us);
}

void setup() {
  // The reset cause, before anything clears it (0 if the bootloader did).
  g_firmware.set_reset_cause(MCUSR);
  MCUSR = 0;
  wdt_disable();

  pinMode(kEnablePin, OUTPUT);
  digitalWrite(kEnablePin, HIGH);
  for (uint8_t wheel = 0; wheel < 2; ++wheel) {
    pinMode(kDirPin[wheel], OUTPUT);
    pinMode(kPwmPin[wheel], OUTPUT);
    analogWrite(kPwmPin[wheel], 0);
  }
  // The encoders drive their outputs (push-pull): no pull-ups.
  for (uint8_t i = 0; i < 4; ++i) pinMode(kEncoderPins[i], INPUT);
  pinMode(kBusyPin, OUTPUT);
  pinMode(kStatusFlagPin, INPUT_PULLUP);
  const uint8_t pins = PIND;
  for (uint8_t wheel = 0; wheel < 2; ++wheel) {
    g_decoder[wheel].reset((pins & kBitA[wheel]) != 0, (pins & kBitB[wheel]) != 0);
  }
  attachInterrupt(digitalPinToInterrupt(2), on_left_a, CHANGE);
  attachInterrupt(digitalPinToInterrupt(3), on_right_a, CHANGE);
  PCMSK2 |= _BV(PCINT21) | _BV(PCINT22);
  PCICR |= _BV(PCIE2);

  Serial.begin(ddsbot::protocol::kBootBaud);
  // A hung loop resets the board; loop() resets the timer every pass.
  wdt_enable(WDTO_250MS);
}

void loop() {
  wdt_reset();
  ddsbot::firmware::Firmware& firmware = g_firmware;
  static uint8_t frame[ddsbot::protocol::kMaxWire];
  uint32_t now_us = micros();

  while (Serial.available() > 0) firmware.on_byte(static_cast<uint8_t>(Serial.read()), now_us);
  write_frame(frame, firmware.take_reply(frame));
  if (const uint32_t baud = firmware.take_baud()) {
    Serial.flush();  // the acknowledgment leaves at the old rate
    Serial.begin(baud);
  }
  write_frame(frame, firmware.hello(now_us, frame));

  for (uint8_t wheel = 0; wheel < 2; ++wheel) {
    if (firmware.encoder_inverted(wheel) != g_encoder_inverted[wheel]) {
      g_encoder_inverted[wheel] = firmware.encoder_inverted(wheel);
      noInterrupts();
      g_decoder[wheel].set_inverted(g_encoder_inverted[wheel]);
      interrupts();
    }
  }

  now_us = micros();
  if (firmware.sample_due(now_us)) {
    PORTC |= _BV(PC2);  // A2: busy
    ddsbot::firmware::WheelSnapshot wheels[2];
    noInterrupts();
    for (uint8_t wheel = 0; wheel < 2; ++wheel) {
      wheels[wheel].counts = g_decoder[wheel].counts();
      wheels[wheel].last_edge_us = g_decoder[wheel].last_edge_us();
      wheels[wheel].edges = g_decoder[wheel].edges();
      wheels[wheel].errors = g_decoder[wheel].errors();
      g_decoder[wheel].clear_edges();
    }
    interrupts();
    const bool driver_fault = (PINB & _BV(PB4)) == 0;
    write_frame(frame, firmware.telemetry(wheels, driver_fault, now_us, frame));
    PORTC &= static_cast<uint8_t>(~_BV(PC2));
  }
  for (uint8_t wheel = 0; wheel < 2; ++wheel) apply_motor(wheel, firmware.motor_pwm(wheel, now_us));
}
