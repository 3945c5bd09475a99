"""The types of the tools' arguments, with the bounds and strictness their schemas show."""

from __future__ import annotations

from typing import Annotated

from pydantic import BeforeValidator, Field

MAX_ID = 200  # characters of a junction id a client may send
# no length bounds in the schema (bytes in every listing): an unknown id, however long, gets
# "unknown junction" with the valid ids, its echo cut to 60 characters
JunctionId = Annotated[str, Field(description="from list_junctions")]
# strict: a boolean is not a phase number (lax pydantic would read true as 1, P1)
PhaseId = Annotated[
    Annotated[str, Field(strict=True, min_length=1, max_length=16)]
    | Annotated[int, Field(strict=True, ge=1, le=999)],
    Field(description='"P1".."Pn" (a bare number n means Pn)'),
]
# every tool takes it; the server's instructions say what it does, once
Detail = Annotated[bool, Field(strict=True)]


def _whole(value: object) -> object:
    """A whole number a model wrote as a float (600.0) is that number; 600.5, "600" and
    true are still refused by the strict check after this."""
    return int(value) if isinstance(value, float) and value.is_integer() else value


# for an int argument: integer-valued floats accepted; it goes after the Field (or around
# the Optional), where the JSON schema keeps the Field's minimum and maximum
WHOLE = BeforeValidator(_whole)
Explanation = Annotated[str, Field(max_length=4000)]
