# Type stub of the vigil package (the extension module vigil._vigil).
import enum
import os
from typing import Any, Callable, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.float64]
PathLike = Union[str, os.PathLike[str]]
AgentRef = Union[int, str]

class ScenarioError(ValueError):
    file: str
    line: Optional[int]
    column: Optional[int]
    field_path: Optional[str]
    message: str
    kind: str  # "bad_data" or "missing_file"

class PlanError(ValueError): ...
class OutputError(OSError): ...

class ConvexZone:
    @staticmethod
    def box(min: ArrayLike, max: ArrayLike) -> ConvexZone: ...
    @staticmethod
    def polygon(vertices: Sequence[ArrayLike]) -> ConvexZone: ...
    @staticmethod
    def halfspaces(normals: Sequence[ArrayLike],
                   offsets: Sequence[float]) -> ConvexZone: ...
    @property
    def dimension(self) -> int: ...
    @property
    def num_faces(self) -> int: ...
    @property
    def normals(self) -> list[Array]: ...
    @property
    def offsets(self) -> list[float]: ...
    def depth(self, point: ArrayLike) -> float: ...
    def contains(self, point: ArrayLike) -> bool: ...
    def inflated(self, margin: float) -> ConvexZone: ...
    def polygon_vertices(self) -> list[Array]: ...

class Fusion(enum.Enum):
    JOINT = ...
    PER_AGENT = ...

class MapGrid:
    min: Array
    max: Array
    spacing: float
    def __init__(self, min: ArrayLike, max: ArrayLike,
                 spacing: float = 1.0) -> None: ...

class InformationOptions:
    locations: list[Array]
    grid: Optional[MapGrid]
    sigma: float
    gain: float
    process_noise: float
    fusion: Fusion
    softmin_temperature: float
    sensor_range: Optional[float]
    measure_start: bool
    measure_goal: bool
    weight: float
    def __init__(self, **fields: Any) -> None: ...
    def validate(self) -> None: ...

class InformationStatistics:
    min: float
    max: float
    mean: float
    softmin: float

class Constraint:
    @property
    def name(self) -> str: ...
    @property
    def type(self) -> str: ...
    @property
    def num_terms(self) -> int: ...
    @property
    def num_rows(self) -> int: ...

class Agent:
    name: str
    start: Array
    goal: Optional[Array]
    max_step: Optional[float]
    def __init__(self, name: str, start: ArrayLike,
                 goal: Optional[ArrayLike] = None,
                 max_step: Optional[float] = None) -> None: ...

class Problem:
    def __init__(self, dimension: int, horizon: int, max_step: float) -> None: ...
    @property
    def dimension(self) -> int: ...
    @property
    def horizon(self) -> int: ...
    @property
    def default_max_step(self) -> float: ...
    @property
    def num_agents(self) -> int: ...
    @property
    def agents(self) -> list[Agent]: ...
    @property
    def num_variables(self) -> int: ...
    @property
    def constraints(self) -> list[Constraint]: ...
    @property
    def objective_terms(self) -> list[str]: ...
    def find_agent(self, name: str) -> int: ...
    def max_step(self, agent: int) -> float: ...
    def add_agent(self, name: str, start: ArrayLike,
                  goal: Optional[ArrayLike] = None,
                  max_step: Optional[float] = None) -> int: ...
    def add_zone(self, name: str, zone: ConvexZone, margin: float = 0.0,
                 segments: bool = True) -> None: ...
    def add_waypoint(self, name: str, point: ArrayLike, radius: float,
                     window: tuple[int, int],
                     agent: Optional[AgentRef] = None) -> None: ...
    def add_meeting(self, name: str, agent_a: AgentRef, agent_b: AgentRef,
                    window: tuple[int, int], distance: float) -> None: ...
    def add_bounds(self, name: str, min: ArrayLike, max: ArrayLike) -> None: ...
    def add_separation(self, name: str, distance: float) -> None: ...
    def add_information_objective(self, options: InformationOptions) -> None: ...
    def add_objective(
            self, name: str,
            function: Callable[[Array], tuple[float, ArrayLike]]) -> None: ...
    def straight_line(self) -> Array: ...
    def objective(self, q: ArrayLike) -> float: ...
    def final_information(self, q: ArrayLike) -> tuple[Array, Array]: ...
    def information_statistics(self, q: ArrayLike) -> InformationStatistics: ...

class SolverStatus(enum.Enum):
    CONVERGED = ...
    INFEASIBLE = ...
    MAX_ITERATIONS = ...
    TIME_LIMIT = ...
    USER_STOP = ...
    NUMERICAL_FAILURE = ...
    INVALID_INPUT = ...
    MEMORY_LIMIT = ...

class SolverMethod(enum.Enum):
    ADMM = ...
    AUGMENTED_LAGRANGIAN = ...

class CallbackResult(enum.Enum):
    CONTINUE = ...
    STOP = ...

class SolverOptions:
    method: SolverMethod
    max_iterations: int
    time_limit_seconds: float
    max_inner_iterations: int
    proximal_weight: float
    initial_repair: bool
    route_around_zones: bool  # deprecated name of initial_repair
    initial_rho: float
    adaptive_rho: bool
    rho_tau: float
    residual_balancing: bool
    rho_mu: float
    min_rho: float
    max_rho: float
    per_constraint_rho: bool
    rho_update_interval: int
    primal_tolerance_abs: float
    primal_tolerance_rel: float
    dual_tolerance_abs: float
    dual_tolerance_rel: float
    feasibility_tolerance: float
    acceptable_residual_factor: float
    acceptable_iterations: int
    polish: bool
    polish_margin: float
    max_polish_iterations: int
    presolve: bool
    detect_infeasibility: bool
    infeasibility_window: int
    infeasibility_threshold: float
    initial_damping: float
    max_damping_retries: int
    max_memory_bytes: float
    num_threads: int
    def __init__(self, **fields: Any) -> None: ...
    def validate(self) -> None: ...

class ConstraintReport:
    name: str
    type: str
    violation: float
    dual_growth: float
    rho: float
    primal_residual: float
    presolve_note: str

class SolverSummary:
    status: SolverStatus
    message: str
    method: SolverMethod
    iterations: int
    initial_objective: float
    final_objective: float
    worst_violation: float
    constraints: list[ConstraintReport]
    infeasible_constraints: list[str]
    presolve_excluded_terms: int
    objective_history: Array
    primal_residual_history: Array
    dual_residual_history: Array
    rho_history: Array
    violation_history: Array
    polish_ran: bool
    polish_succeeded: bool
    polish_iterations: int
    polish_objective_change: float
    polish_max_displacement: float
    inner_iterations: int
    acceptable_level: bool
    warm_start: str
    warm_start_status: str
    initial_detours: int
    total_seconds: float
    objective_seconds: float
    jacobian_seconds: float
    factorization_seconds: float
    projection_seconds: float
    analysis_seconds: float
    num_factorizations: int
    num_analyses: int
    num_variables: int
    num_constraint_rows: int
    num_constraints: int
    num_terms: int
    jacobian_nonzeros: int
    normal_nonzeros: int
    final_primal_residual: float
    final_dual_residual: float
    def is_solution_usable(self) -> bool: ...
    def brief_report(self) -> str: ...
    def full_report(self) -> str: ...

class SolverState:
    def __init__(self) -> None: ...
    @property
    def z(self) -> Array: ...
    @property
    def u(self) -> Array: ...
    @property
    def rho(self) -> Array: ...
    @property
    def layout(self) -> List[Tuple[str, int, int]]: ...
    def empty(self) -> bool: ...

class Iteration:
    iteration: int
    objective: float
    primal_residual: float
    dual_residual: float
    rho: float
    worst_violation: float
    seconds: float
    trajectory: Array

class SolveResult:
    trajectory: Array
    summary: SolverSummary
    state: SolverState

Callback = Callable[[Iteration], Union[None, bool, CallbackResult]]

def solve(problem: Problem, options: Optional[SolverOptions] = None,
          initial: Union[None, ArrayLike, Plan] = None,
          callback: Optional[Callback] = None,
          state: Optional[SolverState] = None) -> SolveResult: ...

class ConstraintViolation:
    name: str
    type: str
    violation: float
    agent: int
    step: int
    detail: str

class VerificationReport:
    constraints: list[ConstraintViolation]
    worst: float
    worst_name: str
    def feasible(self, tolerance: float = 1e-6) -> bool: ...
    def table(self, tolerance: float = 1e-6) -> str: ...

def verify(problem: Problem, q: ArrayLike) -> VerificationReport: ...

class ObservationModel:
    distance: float
    start_checkpoint: bool
    goal_checkpoint: bool
    def __init__(self, distance: float, start_checkpoint: bool = False,
                 goal_checkpoint: bool = False) -> None: ...

class ProtectedZone:
    name: str
    zone: ConvexZone
    def __init__(self, name: str, zone: ConvexZone) -> None: ...

class AuditBreach:
    agent: int
    step_from: int
    step_to: int
    zone: str
    depth: float

class AuditReport:
    secure: bool
    observed_steps: list[list[int]]
    breaches: list[AuditBreach]
    never_observed: list[int]
    closest: Optional[AuditBreach]
    def brief_report(self, problem: Problem) -> str: ...
    def full_report(self, problem: Problem) -> str: ...

def audit(problem: Problem, q: ArrayLike, observation: ObservationModel,
          zones: Sequence[ProtectedZone]) -> AuditReport: ...
def audit_scenario(scenario: Scenario, q: ArrayLike) -> Optional[AuditReport]: ...
def shortest_detour_through(zone: ConvexZone, p1: ArrayLike,
                            p2: ArrayLike) -> tuple[float, Array]: ...

class SecureMethod(enum.Enum):
    MEETINGS = ...
    REACH = ...
    BOTH = ...

class SecureSolveOptions:
    method: SecureMethod
    budget: int
    distance_factor: float
    window_half_width: int
    reach_margin: float
    carry_duals: bool
    def __init__(self, **fields: Any) -> None: ...
    def validate(self) -> None: ...

class SecureMeeting:
    name: str
    agent_a: int
    agent_b: int
    window: tuple[int, int]
    distance: float
    gap_from: int
    gap_to: int
    zone: str

class SecureSolveSummary:
    solver: SolverSummary
    audit: Optional[AuditReport]
    meetings: list[SecureMeeting]
    reach_constraints: list[str]
    solves: int
    solve_iterations: list[int]
    message: str
    def succeeded(self) -> bool: ...
    def brief_report(self, problem: Problem) -> str: ...
    def meetings_report(self, problem: Problem) -> str: ...

class SecureSolveResult:
    trajectory: Array
    summary: SecureSolveSummary
    state: SolverState

def secure_solve(problem: Problem, observation: ObservationModel,
                 zones: Sequence[ProtectedZone],
                 options: Optional[SolverOptions] = None,
                 secure: Optional[SecureSolveOptions] = None,
                 initial: Union[None, ArrayLike, Plan] = None,
                 callback: Optional[Callback] = None,
                 state: Optional[SolverState] = None) -> SecureSolveResult: ...

class GeneratorOptions:
    agents: int
    steps: int
    seed: int
    area_per_agent: float
    grid_spacing: float
    sigma: float
    sensor_range: float
    speed_slack: float
    zones: bool
    meetings: bool
    waypoints: bool
    map: bool
    meeting_distance: float
    waypoint_radius: float
    def __init__(self, **fields: Any) -> None: ...
    def validate(self) -> None: ...

class GeneratedScenario:
    yaml: str
    reference: Array
    num_zones: int
    num_meetings: int
    num_waypoints: int

def generate_scenario(
        options: Optional[GeneratorOptions] = None) -> GeneratedScenario: ...

class RenderOptions:
    title: str
    dt: float
    animate: bool
    seconds_per_step: float
    plot_size: int
    protected_zones: list[str]
    audit: Optional[AuditReport]
    def __init__(self, **fields: Any) -> None: ...

def render_svg(problem: Problem, q: ArrayLike,
               options: Optional[RenderOptions] = None) -> str: ...
def write_svg(problem: Problem, q: ArrayLike, path: PathLike,
              options: Optional[RenderOptions] = None) -> None: ...

class Scenario:
    name: str
    description: str
    source: os.PathLike[str]
    dt: float
    solver: SolverOptions
    initial_plan: Optional[os.PathLike[str]]
    observation: Optional[ObservationModel]
    protected_zones: list[ProtectedZone]
    @property
    def problem(self) -> Problem: ...

def load_scenario(path: PathLike) -> Scenario: ...
def parse_scenario(text: str, source: PathLike = "<string>") -> Scenario: ...

class Plan:
    scenario: str
    horizon: int
    dimension: int
    dt: float
    agent_names: list[str]
    trajectory: Array
    status: str
    message: str
    iterations: int
    objective: float
    information: Optional[InformationStatistics]
    violations: VerificationReport
    infeasible: list[str]
    timing: dict[str, float]
    audit: Optional[AuditReport]
    secure_meetings: list[SecureMeeting]
    state: SolverState
    def __init__(self) -> None: ...
    def to_json(self) -> str: ...
    def to_csv(self) -> str: ...
    @staticmethod
    def from_json(text: str, source: str = "<string>") -> Plan: ...
    def trajectory_for(self, problem: Problem,
                       allow_resample: bool = False) -> Array: ...

def read_plan(path: PathLike) -> Plan: ...
def write_plan(plan: Plan, path: PathLike) -> None: ...
def make_plan(problem: Problem, q: ArrayLike,
              summary: Optional[SolverSummary] = None,
              state: Optional[SolverState] = None, name: str = "",
              dt: float = 1.0) -> Plan: ...
