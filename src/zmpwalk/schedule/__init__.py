"""Walking with a speed command that changes at given times, through the CPG.

>>> from zmpwalk.schedule import parse_schedule, run_schedule
>>> # sp, res = run_schedule("nao-v5", parse_schedule("0:0.06,0.6; 4:0.10,0.7; 8:0.12,0.8"), 14)

CLI: ``zmpwalk walk --robot R --schedule "0:0.06,0.6; 4:0.10,0.7" --duration 12``.
"""

from zmpwalk.schedule.document import schedule_document
from zmpwalk.schedule.parse import Command, format_schedule, parse_schedule
from zmpwalk.schedule.walk import (
    MIN_STEPS,
    ScheduledPlan,
    ScheduleGait,
    command_heights,
    plan_schedule,
    run_schedule,
    segment_energy,
    segment_motion,
)

__all__ = [
    "MIN_STEPS",
    "Command",
    "ScheduleGait",
    "ScheduledPlan",
    "command_heights",
    "format_schedule",
    "parse_schedule",
    "plan_schedule",
    "run_schedule",
    "schedule_document",
    "segment_energy",
    "segment_motion",
]
