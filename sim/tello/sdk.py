"""The drone's side of the Tello SDK: command parsing, answers, and the state string of a `TelloDrone`.

Pure text in, text out; the UDP front-end is `sim.tello.simulator`. The codec shared with the gateway
(`TelloState`, `format_state`) lives in `services.tello_gateway.sdk`.

Answers follow the real firmware where its wording is known (see /work/shared/NOTES.md and the
DJITelloPy issue tracker): `ok`; `out of range` for a `go` outside the SDK limits (a real drone answers
`go 10 10 10 20` so, DJITelloPy issue 236); `unknown command: <text>` (issue 138); `error motor stop`
for a takeoff on a flat battery or a move on the ground (issue 15), and for a takeoff after a crash
(`sim.drone.CRASHED_TAKEOFF_REPLY`: the drone stays down, its state streaming h 0); plain `error` otherwise.
Queries answer in the firmware's units: `speed?` "100.0", `time?` "12s", `height?` "8dm", `tof?` "801mm".
"""

from __future__ import annotations

from dataclasses import dataclass

from schemas.tello import go_refusal
from services.tello_gateway.sdk import MAX_DATAGRAM, TelloState
from sim.drone import DroneRefusedError, TelloDrone

ACTS_WHILE_BUSY = frozenset({"stop", "emergency"})
QUERIES = frozenset({"battery?", "speed?", "time?", "height?", "tof?", "wifi?", "sdk?", "sn?"})
SIMPLE = frozenset({"command", "takeoff", "land", "stop", "emergency", "keepalive"})
REFUSED_GO = "out of range"
SDK_VERSION = "30"
WIFI_SNR = "90"
BARO_BASE_M = 50.0
"""The lab's altitude above sea level as the barometer reads it."""


@dataclass(frozen=True)
class SdkCommand:
    verb: str
    args: tuple[int, ...] = ()
    text: str = ""


@dataclass(frozen=True)
class BadCommand:
    """Not a command the drone knows; `reply` is what the drone answers."""

    reply: str


def parse_command(data: bytes) -> SdkCommand | BadCommand:
    """One datagram from the client; never raises."""
    if len(data) > MAX_DATAGRAM:
        return BadCommand("error")
    try:
        text = data.decode("ascii").strip()
    except UnicodeDecodeError:
        return BadCommand("error")
    words = text.split()
    if not words:
        return BadCommand("error")
    verb = words[0].lower()
    if verb in SIMPLE or verb in QUERIES:
        return SdkCommand(verb, (), text) if len(words) == 1 else BadCommand("error")
    if verb == "go":
        try:
            args = tuple(int(w) for w in words[1:])
        except ValueError:
            return BadCommand("error")
        return SdkCommand("go", args, text) if len(args) == 4 else BadCommand("error")
    return BadCommand(f"unknown command: {text[:64]}")


def answer(drone: TelloDrone, command: SdkCommand | BadCommand) -> str | None:
    """What the drone answers now (None: no answer now, either ignored or an `ok` still to come).

    The caller holds the world lock. Commands before `command` are ignored, as are commands that
    arrive while the drone is busy moving, except `stop` and `emergency`.
    """
    if not drone.sdk_mode:
        if isinstance(command, SdkCommand) and command.verb == "command":
            drone.sdk_mode = True
            drone.heard_command()
            return "ok"
        return None
    if drone.busy and not (isinstance(command, SdkCommand) and command.verb in ACTS_WHILE_BUSY):
        return None
    drone.heard_command()
    if isinstance(command, BadCommand):
        return command.reply
    try:
        return _act(drone, command)
    except DroneRefusedError as refusal:
        return refusal.reply


def _act(drone: TelloDrone, command: SdkCommand) -> str | None:
    verb = command.verb
    if verb in QUERIES:
        return query(drone, verb)
    if verb == "go":
        x, y, z, speed = command.args
        if go_refusal(x, y, z, speed) is not None:
            return REFUSED_GO
        drone.go(x, y, z, speed)
        return None
    if verb == "takeoff":
        drone.takeoff()
        return None
    if verb == "land":
        drone.land()
        return None
    if verb == "stop":
        drone.stop()
    elif verb == "emergency":
        drone.emergency()
    return "ok"


def query(drone: TelloDrone, verb: str) -> str:
    if verb == "battery?":
        return str(drone.battery_pct)
    if verb == "speed?":
        return f"{float(drone.commanded_speed_cmps):.1f}"
    if verb == "time?":
        return f"{int(drone.flight_time_s)}s"
    if verb == "height?":
        return f"{round(_height_cm(drone) / 10)}dm"
    if verb == "tof?":
        return f"{_tof_cm(drone) * 10}mm"
    if verb == "wifi?":
        return WIFI_SNR
    if verb == "sdk?":
        return SDK_VERSION
    return serial_number(drone.drone_id)


def serial_number(drone_id: str) -> str:
    """A stable 14-character serial in the RoboMaster TT's style, derived from the id."""
    digits = "".join(f"{ord(c):02X}" for c in drone_id)[:8]
    return ("0TQZ" + digits).ljust(14, "0")


def _height_cm(drone: TelloDrone) -> int:
    # A falling drone (emergency, crash) still reads its height on the way down: only the floor reads 0, and
    # the gateway's e-stop takes a 0 for the drone confirmed down.
    airborne = drone.flying or drone.mode == "falling"
    return max(0, round(drone.height_m * 100)) if airborne else 0


def _tof_cm(drone: TelloDrone) -> int:
    # The time-of-flight sensor reads about 10 cm with the drone on the floor.
    return max(10, round(drone.height_m * 100))


def drone_state(drone: TelloDrone, *, sdk3: bool = True) -> TelloState:
    """The state datagram's contents: the drone's own view (commanded motion, blind to IMU drift)."""
    v_dms = drone.reported_velocity_mps * 10.0
    warm = min(drone.flight_time_s / 10.0, 30.0)
    return TelloState(
        pitch=0,
        roll=0,
        yaw=0,
        vgx=round(v_dms[0]),
        vgy=round(v_dms[1]),
        vgz=round(v_dms[2]),
        templ=round(55 + warm),
        temph=round(58 + warm),
        tof=_tof_cm(drone),
        h=_height_cm(drone),
        bat=drone.battery_pct,
        baro=round(BARO_BASE_M + drone.height_m, 2),
        time=int(drone.flight_time_s),
        agx=0.0,
        agy=0.0,
        agz=-1000.0,
        mid=-2 if sdk3 else None,
        mx=-200 if sdk3 else -100,
        my=-200 if sdk3 else -100,
        mz=-200 if sdk3 else -100,
        mpry=(0, 0, 0),
    )
