"""helicalc's inputs: the schema of the TOML files (schema.py), one-line errors
(errors.py), and the builder that turns files and overrides into a Study (build.py).

A rotor file has a [rotor] table and may carry [flight] and [solver] (and the
optional [engine] and [tail_rotor]); a flight file (``--flight``) has [flight]
and may carry [solver]. Values are merged in the order rotor file, flight file,
overrides, the later winning; everything becomes SI and radians in build.py,
before the physics core sees it.
"""

from helicalc.config.build import (
    OVERRIDE_KEYS,
    Flight,
    Study,
    air_state,
    build_engine,
    build_rotor,
    build_tail_rotor,
    load_flight_file,
    load_rotor_file,
    load_study,
    polar_compressibility,
    resolve_source,
)
from helicalc.config.errors import ConfigError, first_error, read_toml
from helicalc.config.schema import (
    GRID_AXES,
    MAX_GRID_POINTS,
    THIN_AIRFOIL_DEFAULTS,
    Distribution,
    EngineSection,
    FlightFile,
    FlightSection,
    Grid,
    LinearAirfoil,
    RangeSyntaxError,
    RotorFile,
    RotorSection,
    RotorSpeed,
    SolverSection,
    TailRotorSection,
    parse_range,
)

__all__ = [
    "GRID_AXES", "MAX_GRID_POINTS", "OVERRIDE_KEYS", "THIN_AIRFOIL_DEFAULTS", "ConfigError",
    "Distribution", "EngineSection", "Flight", "FlightFile", "FlightSection", "Grid", "LinearAirfoil",
    "RangeSyntaxError", "RotorFile", "RotorSection", "RotorSpeed", "SolverSection", "Study",
    "TailRotorSection", "air_state", "build_engine", "build_rotor", "build_tail_rotor", "first_error",
    "load_flight_file", "load_rotor_file", "load_study", "parse_range",
    "polar_compressibility", "read_toml", "resolve_source",
]
