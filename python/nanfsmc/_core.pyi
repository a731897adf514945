"""Type stubs of nanfsmc._core (the pybind11 module). Units: levels [cm], voltages [V], time [s]."""
from typing import Any, Callable, Dict, Iterable, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
Adaptation = Literal["per_sample", "continuous"]
UpdateOrder = Literal["update_then_output", "output_then_update"]
AntiWindup = Literal["none", "clamping", "back_calculation"]
DerivativeOn = Literal["error", "measurement"]
MetricSignal = Literal["measured", "truth"]

STATUS_FLAGS: Dict[str, int]

def is_fault(status: ArrayLike) -> Any: ...

class CoupledTank:
    def __init__(self, *, A1_cm2: float = ..., A2_cm2: float = ..., b1_cm2: float = ..., b2_cm2: float = ...,
                 C1: float = ..., C2: float = ..., g_cm_s2: float = ..., Kp_cm3_s_V: float = ...,
                 height_cm: float = ...) -> None: ...
    A1_cm2: float
    A2_cm2: float
    b1_cm2: float
    b2_cm2: float
    C1: float
    C2: float
    g_cm_s2: float
    Kp_cm3_s_V: float
    height_cm: float
    state_dim: int
    @property
    def params(self) -> Dict[str, Any]: ...
    def replace(self, **kwargs: Any) -> "CoupledTank": ...
    def derivative(self, x: ArrayLike, u: float) -> FloatArray: ...
    def steady_voltage_V(self, level2_cm: float) -> float: ...
    def equilibrium(self, voltage_V: float) -> FloatArray: ...
    def volume_cm3(self, x: ArrayLike) -> float: ...

class Diagnostics:
    e2: float
    e2_dot: float
    S: float
    u_hat: float
    u_sd: float
    delta_bar: float
    Q_inv: float
    command: float
    status: int

class PidDiagnostics:
    e2: float
    e2_dot: float
    p: float
    i: float
    d: float
    raw_command: float
    command: float
    status: int

class _Controller:
    def step(self, reference: float, measurement: float, dt_s: float) -> Tuple[float, int]: ...
    def reset(self) -> None: ...
    @property
    def params(self) -> Dict[str, Any]: ...
    @property
    def last_command(self) -> float: ...

class _Adaptive(_Controller):
    @property
    def diagnostics(self) -> Diagnostics: ...
    @property
    def weights(self) -> FloatArray: ...
    @property
    def elapsed_s(self) -> float: ...
    @property
    def in_startup(self) -> bool: ...
    def activations(self, e_bar: float, e_bar_dot: float) -> FloatArray: ...
    @overload
    def delta_bar_of(self, e2: float) -> float: ...
    @overload
    def delta_bar_of(self, e2: ArrayLike) -> FloatArray: ...

class Nanfsmc(_Adaptive):
    def __init__(self, *, k1: float = ..., k_e2: float = ..., k_e2dot: float = ..., clip_normalized: bool = ...,
                 centres: ArrayLike = ..., rho: Union[float, ArrayLike] = ..., rho2: Union[float, ArrayLike] = ...,
                 derivative_tau_s: float = ..., Q_inv: float = ..., adaptation: Adaptation = ..., w_max: float = ...,
                 gamma: float = ..., b_lower: float = ..., boundary_layer: float = ..., startup_duration_s: float = ...,
                 startup_Q_inv: float = ..., startup_delta_bar: float = ..., u_min: float = ..., u_max: float = ...,
                 update_order: UpdateOrder = ..., freeze_adaptation_when_saturated: bool = ...,
                 e: ArrayLike = ..., delta_bar: ArrayLike = ...) -> None: ...

class Ansmc(_Adaptive):
    def __init__(self, *, k1: float = ..., k_e2: float = ..., k_e2dot: float = ..., clip_normalized: bool = ...,
                 centres: ArrayLike = ..., rho: Union[float, ArrayLike] = ..., rho2: Union[float, ArrayLike] = ...,
                 derivative_tau_s: float = ..., Q_inv: float = ..., adaptation: Adaptation = ..., w_max: float = ...,
                 gamma: float = ..., b_lower: float = ..., boundary_layer: float = ..., startup_duration_s: float = ...,
                 startup_Q_inv: float = ..., startup_delta_bar: float = ..., u_min: float = ..., u_max: float = ...,
                 update_order: UpdateOrder = ..., freeze_adaptation_when_saturated: bool = ...,
                 delta_bar: float = ...) -> None: ...

class Pid(_Controller):
    def __init__(self, *, case: int = ..., kp: float = ..., ki: float = ..., kd: float = ..., derivative_tau_s: float = ...,
                 u_min: float = ..., u_max: float = ..., anti_windup: AntiWindup = ..., kt: float = ...,
                 derivative_on: DerivativeOn = ...) -> None: ...
    @property
    def diagnostics(self) -> PidDiagnostics: ...
    @property
    def integral(self) -> float: ...

Controller = Union[Nanfsmc, Ansmc, Pid]

class Rig:
    def __init__(self, *, Ts_s: float = ..., substeps: int = ..., delay_s: float = ..., noise_std: float = ...,
                 seed: int = ..., u_min: float = ..., u_max: float = ..., record_every: int = ...) -> None: ...
    Ts_s: float
    substeps: int
    delay_s: float
    noise_std: float
    seed: int
    u_min: float
    u_max: float
    record_every: int
    delay_samples: int
    @property
    def params(self) -> Dict[str, Any]: ...
    def replace(self, **kwargs: Any) -> "Rig": ...

class Scenario:
    def __init__(self, *, reference: Sequence[Tuple[float, float]], disturbances: Sequence[Tuple[float, int, float]] = ...,
                 duration_s: float = ..., initial_state: Optional[ArrayLike] = ..., name: str = ...) -> None: ...
    name: str
    duration_s: float
    reference: List[Tuple[float, float]]  # channel 0
    references: List[List[Tuple[float, float]]]  # one per output channel
    channels: int
    disturbances: List[Tuple[float, int, float]]
    initial_state: FloatArray
    event_times_s: List[float]
    @overload
    def reference_at(self, t_s: float, channel: int = ...) -> float: ...
    @overload
    def reference_at(self, t_s: ArrayLike, channel: int = ...) -> FloatArray: ...

def benchmark(which: int) -> Scenario: ...
def paper_rig(delay_s: float = ..., noise_std: float = ..., seed: int = ...) -> Rig: ...

class Trace:
    t_s: FloatArray
    reference: FloatArray
    output_true: FloatArray
    output_measured: FloatArray
    command: FloatArray
    u_hat: FloatArray
    u_sd: FloatArray
    S: FloatArray
    delta_bar: FloatArray
    w: FloatArray
    status: npt.NDArray[np.uint8]
    channels: int
    inputs: int
    n_weights: int
    output_unit: str
    input_unit: str
    def __getitem__(self, key: str) -> np.ndarray: ...
    def __contains__(self, key: str) -> bool: ...
    def __len__(self) -> int: ...
    def keys(self) -> List[str]: ...
    def to_dict(self) -> Dict[str, np.ndarray]: ...
    def to_csv(self, path: str) -> None: ...

def simulate(plant: CoupledTank, controller: Controller, scenario: Scenario, rig: Rig = ...) -> Trace: ...

class ErrorIndices:
    iae: float
    ise: float
    mae: float
    itae: float
    samples: int
    def as_dict(self) -> Dict[str, float]: ...

class Transient:
    t_event_s: float
    target: float
    peak: float
    trough: float
    overshoot: float
    undershoot: float
    settling_s: float
    total_variation_command: float
    band: float

def error_indices(t_s: ArrayLike, reference: ArrayLike, output: ArrayLike, begin: int = ...,
                  end: Optional[int] = ...) -> ErrorIndices: ...
def transients(t_s: ArrayLike, reference: ArrayLike, output: ArrayLike, event_times_s: ArrayLike,
               band: float = ..., command: Optional[ArrayLike] = ...) -> List[Transient]: ...
def total_variation(command: ArrayLike) -> float: ...

# ---- the study layer (nanfsmc::studies) --------------------------------------------------------------

__version__: str

def run_batch(specs: Sequence[Dict[str, Any]], *, threads: int = ...,
              progress: Optional[Callable[[int, int], None]] = ...) -> List[Dict[str, Any]]: ...
def plant_kinds() -> List[str]: ...
def controller_kinds(plant: str) -> List[str]: ...
def scenario_kinds(plant: str) -> List[str]: ...
def spec_parameters(plant: str = ..., controller: str = ...) -> Dict[str, str]: ...

class ChannelResult:
    truth: ErrorIndices
    measured: ErrorIndices
    transients: List[Transient]

class RunRow:
    error: str
    channels: List[ChannelResult]
    tv: FloatArray
    max_abs_w: float
    faults: int
    wall_s: float
    metrics: Dict[str, float]
    trace: Optional[Trace]

class Spread:
    mean: float
    std: float
    min: float
    max: float

class BenchmarkRuns:
    benchmark: int
    controller: str
    runs: List[RunRow]
    IAE: Spread
    MAE: Spread
    ITAE: Spread
    ISE: Spread
    TV: Spread

class CalibrationGrid:
    def __init__(self, *, delay_s: ArrayLike, noise_std: ArrayLike, seeds: Sequence[int] = ...) -> None: ...
    @staticmethod
    def standard() -> "CalibrationGrid": ...
    @staticmethod
    def quick() -> "CalibrationGrid": ...
    delay_s: FloatArray
    noise_std: FloatArray
    seeds: List[int]
    runs: int

class CalibrationPoint:
    delay_s: float
    noise_std: float
    mae: FloatArray
    iae: FloatArray
    objective: float

class CalibrationResult:
    grid: CalibrationGrid
    best: CalibrationPoint
    points: List[CalibrationPoint]
    def best_points(self, n: int) -> List[CalibrationPoint]: ...

def calibrate(grid: CalibrationGrid = ..., *, threads: int = ...,
              progress: Optional[Callable[[int, int], None]] = ...) -> CalibrationResult: ...

class VariantResult:
    name: str
    IAE: FloatArray
    TV: FloatArray

class PaperStudy:
    calibration: CalibrationResult
    best: CalibrationPoint
    seeds: List[int]
    settling_band: float
    runs: List[BenchmarkRuns]
    pid_cases: List[Trace]
    variants: List[VariantResult]
    def benchmark_runs(self, benchmark: int) -> List[BenchmarkRuns]: ...
    def traces(self, benchmark: int) -> Dict[str, Trace]: ...
    def tables_markdown(self) -> str: ...
    def tables_csv(self) -> str: ...
    def calibration_csv(self) -> str: ...
    def write(self, out_dir: str) -> List[str]: ...

def paper_study_runs(*, quick: bool = ..., seeds: int = ...) -> int: ...
def paper_study(*, quick: bool = ..., seeds: int = ..., threads: int = ...,
                progress: Optional[Callable[[int, int], None]] = ...) -> PaperStudy: ...
def improvement_pct(a: float, b: float) -> float: ...

class paper:
    PID_CASES: List[Dict[str, float]]
    TABLE3: List[Dict[str, float]]
    TABLE4: List[Dict[str, float]]
    TABLE5: List[Dict[str, float]]
    CONTROLLERS: Tuple[str, str, str]
    TRANSIENTS: List[Dict[str, Any]]

# ---- MIMO: the quadruple tank and the QTS benchmark --------------------------------------------------

ComplexArray = npt.NDArray[np.complex128]
QtsSetting = Literal["P-", "P+"]
QtsController = Literal["nanfsmc", "ansmc", "pid", "nanfsmc_cross", "NANFSMC", "ANSMC", "PID", "NANFSMC+x"]
QtsPairing = Literal["rga", "diagonal", "swapped"]

#: controller key (qts_run argument) -> display name, in table order
QTS_CONTROLLERS: Dict[str, str]
QTS_SETTINGS: Tuple[str, str]

class QuadrupleTank:
    """Johansson's quadruple tank; defaults: geometry + setting P-. Levels [cm], pump voltages [V]."""
    def __init__(self, *, A1_cm2: float = ..., A2_cm2: float = ..., A3_cm2: float = ..., A4_cm2: float = ...,
                 outlet1_cm2: float = ..., outlet2_cm2: float = ..., outlet3_cm2: float = ..., outlet4_cm2: float = ...,
                 k1_cm3_Vs: float = ..., k2_cm3_Vs: float = ..., gamma1: float = ..., gamma2: float = ...,
                 kc_V_cm: float = ..., g_cm_s2: float = ..., height_cm: float = ...) -> None: ...
    A1_cm2: float
    A2_cm2: float
    A3_cm2: float
    A4_cm2: float
    outlet1_cm2: float
    outlet2_cm2: float
    outlet3_cm2: float
    outlet4_cm2: float
    k1_cm3_Vs: float
    k2_cm3_Vs: float
    gamma1: float
    gamma2: float
    kc_V_cm: float
    g_cm_s2: float
    height_cm: float
    state_dim: int
    input_dim: int
    @property
    def params(self) -> Dict[str, Any]: ...
    def replace(self, **kwargs: Any) -> "QuadrupleTank": ...
    def derivative(self, x: ArrayLike, u: Union[float, ArrayLike]) -> FloatArray: ...
    def output(self, x: ArrayLike) -> FloatArray: ...
    def volume_cm3(self, x: ArrayLike) -> float: ...

def quadruple_tank_minimum_phase() -> QuadrupleTank: ...
def quadruple_tank_nonminimum_phase() -> QuadrupleTank: ...
def quadruple_tank_params(setting: QtsSetting) -> QuadrupleTank: ...
def quadruple_tank_v0(setting: QtsSetting) -> FloatArray: ...

class QuadrupleTankOperatingPoint:
    v_V: FloatArray  # (2,) [V]
    h_cm: FloatArray  # (4,) [cm]
    feasible: bool

def quadruple_tank_equilibrium(params: QuadrupleTank, v_V: Union[float, ArrayLike]) -> FloatArray: ...
def quadruple_tank_operating_point(params: QuadrupleTank, h1_cm: float, h2_cm: float) -> QuadrupleTankOperatingPoint: ...

class QuadrupleTankLinearization:
    plant: QuadrupleTank
    v0_V: FloatArray  # (2,) [V]
    h0_cm: FloatArray  # (4,) [cm]
    T_s: FloatArray  # (4,) [s]
    A: FloatArray  # (4, 4)
    B: FloatArray  # (4, 2)
    C: FloatArray  # (2, 4)
    dc_gain: FloatArray  # (2, 2) G(0)
    rga: FloatArray  # (2, 2)
    lambda_: float  # RGA_11 (``lambda`` is a Python keyword)
    transmission_zeros: ComplexArray  # (2,) [rad/s], sorted by real part
    minimum_phase: bool
    @overload
    def transfer_matrix(self, s: complex) -> ComplexArray: ...  # (2, 2)
    @overload
    def transfer_matrix(self, s: ArrayLike) -> ComplexArray: ...  # s.shape + (2, 2)

def quadruple_tank_linearize(params: QuadrupleTank, v0_V: Union[float, ArrayLike]) -> QuadrupleTankLinearization: ...

def qts_pairing(setting: QtsSetting = ..., pairing: QtsPairing = ...) -> Tuple[int, int]: ...
def qts_benchmark(time_scale: float = ...) -> Scenario: ...
def qts_rig(seed: int = ..., delay_s: float = ..., noise_std: float = ...) -> Rig: ...
def qts_run(setting: QtsSetting = ..., controller: QtsController = ..., seed: Optional[int] = ...,
            pairing: QtsPairing = ..., *, time_scale: float = ..., rig: Optional[Rig] = ...) -> Trace:
    """2-channel Trace: reference, output_true, output_measured, u_hat, u_sd, S, delta_bar (N, 2)
    [column c = output y_c]; command (N, 2) [column i = pump i]; w (N, 2, n_weights) (15, 45 for nanfsmc_cross,
    0 for PID); one row per 0.1 s."""
    ...

class QtsTableRow:
    setting: str
    pairing: str
    pumps: Tuple[int, int]
    pairing_label: str
    controller: str
    channel: int  # 0-based
    IAE: Spread
    MAE: Spread
    ITAE: Spread
    ISE: Spread
    TV: Spread

class QtsTable:
    seeds: List[int]
    rows: List[QtsTableRow]
    def report(self) -> str: ...
    def markdown(self) -> str: ...
    def csv(self) -> str: ...

def qts_table(seeds: Sequence[int] = ..., *, threads: int = ...,
              progress: Optional[Callable[[int, int], None]] = ...) -> QtsTable: ...
def qts_linearization_summary(setting: QtsSetting) -> str: ...
