"""GLSL language versions and profiles.

GLSL 1.10 §3.3: "Shaders that do not include a #version directive will be
treated as targeting version 1.10."  ES versions carry the profile ``es``.
"""

from __future__ import annotations

from .records import record

DESKTOP_VERSIONS = (110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460)
ES_VERSIONS = (100, 300, 310, 320)


@record(frozen=True, slots=True, order=True)
class Version:
    """A GLSL version: ``Version(110)``, ``Version(330, "core")``, ``Version(100, "es")``."""

    number: int
    profile: str = ""  # "", "core", "compatibility" or "es"

    @property
    def is_es(self) -> bool:
        return self.profile == "es"

    @property
    def is_desktop(self) -> bool:
        return not self.is_es

    def __str__(self) -> str:
        return f"{self.number} {self.profile}".strip()

    @property
    def line_directive_names_next_line(self) -> bool:
        """True where ``#line N`` numbers the *following* line N (GLSL 3.30+
        and every ES version); below 3.30 the following line is N+1."""
        return self.is_es or self.number >= 330

    @classmethod
    def parse(cls, text: str) -> "Version":
        """Parse ``"110"``, ``"1.20"``, ``"330 core"``, ``"300 es"``, ``"100"``."""
        parts = text.split()
        if not parts:
            raise ValueError("empty GLSL version")
        head = parts[0]
        if "." in head:
            number = int(round(float(head) * 100))
        elif head.isdigit():
            number = int(head)
        else:
            raise ValueError(f"not a GLSL version: {text!r}")
        profile = parts[1] if len(parts) > 1 else ("es" if number == 100 else "")
        if profile not in ("", "core", "compatibility", "es"):
            raise ValueError(f"unknown GLSL profile {profile!r}")
        return cls(number, profile)


GLSL_110 = Version(110)
GLSL_120 = Version(120)
ESSL_100 = Version(100, "es")
