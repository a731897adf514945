# SPDX-License-Identifier: BSD-3-Clause
"""The error messages Hypothesis found (tests/python/test_properties.py, the CI example count) that
name no argument: pybind11's dump of overloads or a message without the argument's name. They
belong to the work on error messages and validation; each is an xfail(strict=True) of
test_every_error_names_the_argument with the shortest call found, so an entry must go as soon as
its messages are fixed (the test then passes and the strict mark fails it)."""

KNOWN = {
    'nf.Ansmc':
        "9 calls; e.g. nf.Ansmc([0.01]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.Ansmc(**kwargs) Invoked with: [0.01]",
    'nf.Ansmc.activations':
        "12 calls; e.g. <Ansmc>.activations(0.01, 0.0, -1): pybind11's generic message: activations(): incompatible function arguments. 1. (self: nanfsmc._core.Ansmc, e_bar: typing.SupportsFloat",
    'nf.Ansmc.delta_bar_of':
        "9 calls; e.g. <Ansmc>.delta_bar_of(): pybind11's generic message: delta_bar_of(): incompatible function arguments. 1. (self: nanfsmc._core.Ansmc, e2: object) -> object Invoked with: An",
    'nf.Ansmc.next':
        "10 calls; e.g. <Ansmc>.next(0.0, state=10**20): pybind11's generic message: next(): incompatible function arguments. 1. (self: nanfsmc._core.Ansmc, state: object, reference: object, mea",
    'nf.Ansmc.reset':
        "7 calls; e.g. <Ansmc>.reset([]): pybind11's generic message: reset(): incompatible function arguments. 1. (self: nanfsmc._core.Ansmc) -> None Invoked with: Ansmc(k1=0.1, k_e2=0.0333333",
    'nf.Ansmc.set_state':
        "7 calls; e.g. <Ansmc>.set_state(): pybind11's generic message: set_state(): incompatible function arguments. 1. (self: nanfsmc._core.Ansmc, state: object) -> None Invoked with: Ansmc(k",
    'nf.Ansmc.state':
        "7 calls; e.g. <Ansmc>.state([]): pybind11's generic message: state(): incompatible function arguments. 1. (self: nanfsmc._core.Ansmc) -> dict Invoked with: Ansmc(k1=0.1, k_e2=0.0333333",
    'nf.Ansmc.step':
        "10 calls; e.g. <Ansmc>.step(10.0, 8.0): pybind11's generic message: step(): incompatible function arguments. 1. (self: nanfsmc._core.Ansmc, reference: object, measurement: object, dt_s:",
    'nf.CalibrationGrid':
        "7 calls; e.g. nf.CalibrationGrid(): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.CalibrationGrid(*, delay_s: object, noise_std: object, ",
    'nf.CalibrationGrid.quick':
        "7 calls; e.g. nf.CalibrationGrid.quick([]): pybind11's generic message: quick(): incompatible function arguments. 1. () -> nanfsmc._core.CalibrationGrid Invoked with: []",
    'nf.CalibrationGrid.standard':
        "7 calls; e.g. nf.CalibrationGrid.standard([]): pybind11's generic message: standard(): incompatible function arguments. 1. () -> nanfsmc._core.CalibrationGrid Invoked with: []",
    'nf.CalibrationResult.best_points':
        "12 calls; e.g. <CalibrationResult>.best_points(): pybind11's generic message: best_points(): incompatible function arguments. 1. (self: nanfsmc._core.CalibrationResult, n: typing.Suppor",
    'nf.CoupledTank':
        "9 calls; e.g. nf.CoupledTank([0.01]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.CoupledTank(**kwargs) Invoked with: [0.01]",
    'nf.CoupledTank.derivative':
        "9 calls; e.g. <CoupledTank>.derivative(): pybind11's generic message: derivative(): incompatible function arguments. 1. (self: nanfsmc._core.CoupledTank, x: object, u: object) -> typin",
    'nf.CoupledTank.equilibrium':
        "10 calls; e.g. <CoupledTank>.equilibrium(): pybind11's generic message: equilibrium(): incompatible function arguments. 1. (self: nanfsmc._core.CoupledTank, voltage_V: typing.SupportsFl",
    'nf.CoupledTank.output':
        "7 calls; e.g. <CoupledTank>.output(): pybind11's generic message: output(): incompatible function arguments. 1. (self: nanfsmc._core.CoupledTank, x: object) -> typing.Annotated[numpy.t",
    'nf.CoupledTank.replace':
        "5 calls; e.g. <CoupledTank>.replace(-1): pybind11's generic message: replace(): incompatible function arguments. 1. (self: nanfsmc._core.CoupledTank, **kwargs) -> nanfsmc._core.Coupled",
    'nf.CoupledTank.steady_voltage_V':
        "10 calls; e.g. <CoupledTank>.steady_voltage_V(): pybind11's generic message: steady_voltage_V(): incompatible function arguments. 1. (self: nanfsmc._core.CoupledTank, level2_cm: typing.",
    'nf.CoupledTank.step_zoh':
        "10 calls; e.g. <CoupledTank>.step_zoh(0.0, x=10**20): pybind11's generic message: step_zoh(): incompatible function arguments. 1. (self: nanfsmc._core.CoupledTank, x: object, u: object,",
    'nf.CoupledTank.volume_cm3':
        "9 calls; e.g. <CoupledTank>.volume_cm3(): pybind11's generic message: volume_cm3(): incompatible function arguments. 1. (self: nanfsmc._core.CoupledTank, x: object) -> float Invoked wi",
    'nf.DcMotorArm':
        "9 calls; e.g. nf.DcMotorArm([0.01]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.DcMotorArm(**kwargs) Invoked with: [0.01]",
    'nf.DcMotorArm.derivative':
        "9 calls; e.g. <DcMotorArm>.derivative(): pybind11's generic message: derivative(): incompatible function arguments. 1. (self: nanfsmc._core.DcMotorArm, x: object, u: object) -> typing.",
    'nf.DcMotorArm.output':
        "7 calls; e.g. <DcMotorArm>.output(): pybind11's generic message: output(): incompatible function arguments. 1. (self: nanfsmc._core.DcMotorArm, x: object) -> typing.Annotated[numpy.typ",
    'nf.DcMotorArm.replace':
        "5 calls; e.g. <DcMotorArm>.replace(-1): pybind11's generic message: replace(): incompatible function arguments. 1. (self: nanfsmc._core.DcMotorArm, **kwargs) -> nanfsmc._core.DcMotorAr",
    'nf.DcMotorArm.step_zoh':
        "10 calls; e.g. <DcMotorArm>.step_zoh(0.0, x=10**20): pybind11's generic message: step_zoh(): incompatible function arguments. 1. (self: nanfsmc._core.DcMotorArm, x: object, u: object, d",
    'nf.DecentralizedPid':
        "6 calls; e.g. nf.DecentralizedPid([]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.DecentralizedPid(**kwargs) Invoked with: []",
    'nf.DecentralizedPid.diagnostics':
        "11 calls; e.g. <DecentralizedPid>.diagnostics(): pybind11's generic message: diagnostics(): incompatible function arguments. 1. (self: nanfsmc._core.DecentralizedPid, channel: typing.Su",
    'nf.DecentralizedPid.next':
        "10 calls; e.g. <DecentralizedPid>.next(0.0, state=10**20): pybind11's generic message: next(): incompatible function arguments. 1. (self: nanfsmc._core.DecentralizedPid, state: object, ",
    'nf.DecentralizedPid.reset':
        "7 calls; e.g. <DecentralizedPid>.reset([]): pybind11's generic message: reset(): incompatible function arguments. 1. (self: nanfsmc._core.DecentralizedPid) -> None Invoked with: Decent",
    'nf.DecentralizedPid.set_state':
        "7 calls; e.g. <DecentralizedPid>.set_state(): pybind11's generic message: set_state(): incompatible function arguments. 1. (self: nanfsmc._core.DecentralizedPid, state: object) -> None",
    'nf.DecentralizedPid.state':
        "7 calls; e.g. <DecentralizedPid>.state([]): pybind11's generic message: state(): incompatible function arguments. 1. (self: nanfsmc._core.DecentralizedPid) -> dict Invoked with: Decent",
    'nf.DecentralizedPid.step':
        "10 calls; e.g. <DecentralizedPid>.step(10.0, 8.0): pybind11's generic message: step(): incompatible function arguments. 1. (self: nanfsmc._core.DecentralizedPid, reference: object, meas",
    'nf.MimoAnsmc':
        "6 calls; e.g. nf.MimoAnsmc([]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.MimoAnsmc(**kwargs) Invoked with: []",
    'nf.MimoAnsmc.diagnostics':
        "11 calls; e.g. <MimoAnsmc>.diagnostics(): pybind11's generic message: diagnostics(): incompatible function arguments. 1. (self: nanfsmc._core.MimoAnsmc, channel: typing.SupportsInt | ty",
    'nf.MimoAnsmc.next':
        "10 calls; e.g. <MimoAnsmc>.next(0.0, state=10**20): pybind11's generic message: next(): incompatible function arguments. 1. (self: nanfsmc._core.MimoAnsmc, state: object, reference: obj",
    'nf.MimoAnsmc.reset':
        "7 calls; e.g. <MimoAnsmc>.reset([]): pybind11's generic message: reset(): incompatible function arguments. 1. (self: nanfsmc._core.MimoAnsmc) -> None Invoked with: MimoAnsmc(pairing=(0",
    'nf.MimoAnsmc.set_state':
        "7 calls; e.g. <MimoAnsmc>.set_state(): pybind11's generic message: set_state(): incompatible function arguments. 1. (self: nanfsmc._core.MimoAnsmc, state: object) -> None Invoked with:",
    'nf.MimoAnsmc.state':
        "7 calls; e.g. <MimoAnsmc>.state([]): pybind11's generic message: state(): incompatible function arguments. 1. (self: nanfsmc._core.MimoAnsmc) -> dict Invoked with: MimoAnsmc(pairing=(0",
    'nf.MimoAnsmc.step':
        "10 calls; e.g. <MimoAnsmc>.step(10.0, 8.0): pybind11's generic message: step(): incompatible function arguments. 1. (self: nanfsmc._core.MimoAnsmc, reference: object, measurement: objec",
    'nf.MimoAnsmc.weights':
        "11 calls; e.g. <MimoAnsmc>.weights(): pybind11's generic message: weights(): incompatible function arguments. 1. (self: nanfsmc._core.MimoAnsmc, channel: typing.SupportsInt | typing.Sup",
    'nf.MimoNanfsmc':
        "6 calls; e.g. nf.MimoNanfsmc([]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.MimoNanfsmc(**kwargs) Invoked with: []",
    'nf.MimoNanfsmc.diagnostics':
        "11 calls; e.g. <MimoNanfsmc>.diagnostics(): pybind11's generic message: diagnostics(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmc, channel: typing.SupportsInt ",
    'nf.MimoNanfsmc.next':
        "10 calls; e.g. <MimoNanfsmc>.next(0.0, state=10**20): pybind11's generic message: next(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmc, state: object, reference:",
    'nf.MimoNanfsmc.reset':
        "7 calls; e.g. <MimoNanfsmc>.reset([]): pybind11's generic message: reset(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmc) -> None Invoked with: MimoNanfsmc(pair",
    'nf.MimoNanfsmc.set_state':
        "7 calls; e.g. <MimoNanfsmc>.set_state(): pybind11's generic message: set_state(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmc, state: object) -> None Invoked w",
    'nf.MimoNanfsmc.state':
        "7 calls; e.g. <MimoNanfsmc>.state([]): pybind11's generic message: state(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmc) -> dict Invoked with: MimoNanfsmc(pair",
    'nf.MimoNanfsmc.step':
        "10 calls; e.g. <MimoNanfsmc>.step(10.0, 8.0): pybind11's generic message: step(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmc, reference: object, measurement: o",
    'nf.MimoNanfsmc.weights':
        "11 calls; e.g. <MimoNanfsmc>.weights(): pybind11's generic message: weights(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmc, channel: typing.SupportsInt | typing",
    'nf.MimoNanfsmcCross':
        "6 calls; e.g. nf.MimoNanfsmcCross([]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.MimoNanfsmcCross(**kwargs) Invoked with: []",
    'nf.MimoNanfsmcCross.diagnostics':
        "11 calls; e.g. <MimoNanfsmcCross>.diagnostics(): pybind11's generic message: diagnostics(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmcCross, channel: typing.Su",
    'nf.MimoNanfsmcCross.next':
        "10 calls; e.g. <MimoNanfsmcCross>.next(0.0, state=10**20): pybind11's generic message: next(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmcCross, state: object, ",
    'nf.MimoNanfsmcCross.reset':
        "7 calls; e.g. <MimoNanfsmcCross>.reset([]): pybind11's generic message: reset(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmcCross) -> None Invoked with: MimoNa",
    'nf.MimoNanfsmcCross.set_state':
        "7 calls; e.g. <MimoNanfsmcCross>.set_state(): pybind11's generic message: set_state(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmcCross, state: object) -> None",
    'nf.MimoNanfsmcCross.state':
        "7 calls; e.g. <MimoNanfsmcCross>.state([]): pybind11's generic message: state(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmcCross) -> dict Invoked with: MimoNa",
    'nf.MimoNanfsmcCross.step':
        "10 calls; e.g. <MimoNanfsmcCross>.step(10.0, 8.0): pybind11's generic message: step(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmcCross, reference: object, meas",
    'nf.MimoNanfsmcCross.weights':
        "11 calls; e.g. <MimoNanfsmcCross>.weights(): pybind11's generic message: weights(): incompatible function arguments. 1. (self: nanfsmc._core.MimoNanfsmcCross, channel: typing.SupportsIn",
    'nf.Nanfsmc':
        "9 calls; e.g. nf.Nanfsmc([0.01]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.Nanfsmc(**kwargs) Invoked with: [0.01]",
    'nf.Nanfsmc.activations':
        "12 calls; e.g. <Nanfsmc>.activations(0.01, 0.0, -1): pybind11's generic message: activations(): incompatible function arguments. 1. (self: nanfsmc._core.Nanfsmc, e_bar: typing.SupportsF",
    'nf.Nanfsmc.delta_bar_of':
        "9 calls; e.g. <Nanfsmc>.delta_bar_of(): pybind11's generic message: delta_bar_of(): incompatible function arguments. 1. (self: nanfsmc._core.Nanfsmc, e2: object) -> object Invoked with",
    'nf.Nanfsmc.next':
        "10 calls; e.g. <Nanfsmc>.next(0.0, state=10**20): pybind11's generic message: next(): incompatible function arguments. 1. (self: nanfsmc._core.Nanfsmc, state: object, reference: object,",
    'nf.Nanfsmc.reset':
        "7 calls; e.g. <Nanfsmc>.reset([]): pybind11's generic message: reset(): incompatible function arguments. 1. (self: nanfsmc._core.Nanfsmc) -> None Invoked with: Nanfsmc(k1=0.1, k_e2=0.0",
    'nf.Nanfsmc.set_state':
        "7 calls; e.g. <Nanfsmc>.set_state(): pybind11's generic message: set_state(): incompatible function arguments. 1. (self: nanfsmc._core.Nanfsmc, state: object) -> None Invoked with: Nan",
    'nf.Nanfsmc.state':
        "7 calls; e.g. <Nanfsmc>.state([]): pybind11's generic message: state(): incompatible function arguments. 1. (self: nanfsmc._core.Nanfsmc) -> dict Invoked with: Nanfsmc(k1=0.1, k_e2=0.0",
    'nf.Nanfsmc.step':
        "10 calls; e.g. <Nanfsmc>.step(10.0, 8.0): pybind11's generic message: step(): incompatible function arguments. 1. (self: nanfsmc._core.Nanfsmc, reference: object, measurement: object, d",
    'nf.PaperStudy.calibration_csv':
        "7 calls; e.g. <PaperStudy>.calibration_csv([]): pybind11's generic message: calibration_csv(): incompatible function arguments. 1. (self: nanfsmc._core.PaperStudy) -> str Invoked with:",
    'nf.PaperStudy.tables_csv':
        "7 calls; e.g. <PaperStudy>.tables_csv([]): pybind11's generic message: tables_csv(): incompatible function arguments. 1. (self: nanfsmc._core.PaperStudy) -> str Invoked with: PaperStud",
    'nf.PaperStudy.tables_markdown':
        "7 calls; e.g. <PaperStudy>.tables_markdown([]): pybind11's generic message: tables_markdown(): incompatible function arguments. 1. (self: nanfsmc._core.PaperStudy) -> str Invoked with:",
    'nf.Pid':
        "9 calls; e.g. nf.Pid([0.01]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.Pid(**kwargs) Invoked with: [0.01]",
    'nf.Pid.next':
        "10 calls; e.g. <Pid>.next(0.0, state=10**20): pybind11's generic message: next(): incompatible function arguments. 1. (self: nanfsmc._core.Pid, state: object, reference: object, measure",
    'nf.Pid.reset':
        "7 calls; e.g. <Pid>.reset([]): pybind11's generic message: reset(): incompatible function arguments. 1. (self: nanfsmc._core.Pid) -> None Invoked with: Pid(kp=1.0, ki=0.0458, kd=1.2, d",
    'nf.Pid.set_state':
        "7 calls; e.g. <Pid>.set_state(): pybind11's generic message: set_state(): incompatible function arguments. 1. (self: nanfsmc._core.Pid, state: object) -> None Invoked with: Pid(kp=1.0,",
    'nf.Pid.state':
        "7 calls; e.g. <Pid>.state([]): pybind11's generic message: state(): incompatible function arguments. 1. (self: nanfsmc._core.Pid) -> dict Invoked with: Pid(kp=1.0, ki=0.0458, kd=1.2, d",
    'nf.Pid.step':
        "10 calls; e.g. <Pid>.step(10.0, 8.0): pybind11's generic message: step(): incompatible function arguments. 1. (self: nanfsmc._core.Pid, reference: object, measurement: object, dt_s: obj",
    'nf.PythonPlant':
        "8 calls; e.g. nf.PythonPlant(): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.PythonPlant(rhs: object, output: object, *, state_dim: typi",
    'nf.QtsTable.csv':
        "7 calls; e.g. <QtsTable>.csv([]): pybind11's generic message: csv(): incompatible function arguments. 1. (self: nanfsmc._core.QtsTable) -> str Invoked with: QtsTable(), []",
    'nf.QtsTable.markdown':
        "7 calls; e.g. <QtsTable>.markdown([]): pybind11's generic message: markdown(): incompatible function arguments. 1. (self: nanfsmc._core.QtsTable) -> str Invoked with: QtsTable(), []",
    'nf.QtsTable.report':
        "7 calls; e.g. <QtsTable>.report([]): pybind11's generic message: report(): incompatible function arguments. 1. (self: nanfsmc._core.QtsTable) -> str Invoked with: QtsTable(), []",
    'nf.QuadrupleTank':
        "9 calls; e.g. nf.QuadrupleTank([0.01]): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.QuadrupleTank(**kwargs) Invoked with: [0.01]",
    'nf.QuadrupleTank.derivative':
        "9 calls; e.g. <QuadrupleTank>.derivative(): pybind11's generic message: derivative(): incompatible function arguments. 1. (self: nanfsmc._core.QuadrupleTank, x: object, u: object) -> t",
    'nf.QuadrupleTank.output':
        "7 calls; e.g. <QuadrupleTank>.output(): pybind11's generic message: output(): incompatible function arguments. 1. (self: nanfsmc._core.QuadrupleTank, x: object) -> typing.Annotated[num",
    'nf.QuadrupleTank.replace':
        "5 calls; e.g. <QuadrupleTank>.replace(-1): pybind11's generic message: replace(): incompatible function arguments. 1. (self: nanfsmc._core.QuadrupleTank, **kwargs) -> nanfsmc._core.Qua",
    'nf.QuadrupleTank.step_zoh':
        "10 calls; e.g. <QuadrupleTank>.step_zoh(0.0, x=10**20): pybind11's generic message: step_zoh(): incompatible function arguments. 1. (self: nanfsmc._core.QuadrupleTank, x: object, u: obj",
    'nf.QuadrupleTank.volume_cm3':
        "9 calls; e.g. <QuadrupleTank>.volume_cm3(): pybind11's generic message: volume_cm3(): incompatible function arguments. 1. (self: nanfsmc._core.QuadrupleTank, x: object) -> float Invoke",
    'nf.Rig':
        "9 calls; e.g. nf.Rig(0.0, delay_s=10**20): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.Rig(**kwargs) Invoked with: 0.0; kwargs: delay_s",
    'nf.Rig.replace':
        "5 calls; e.g. <Rig>.replace(-1): pybind11's generic message: replace(): incompatible function arguments. 1. (self: nanfsmc._core.Rig, **kwargs) -> nanfsmc._core.Rig Invoked with: Rig(T",
    'nf.Scenario':
        "7 calls; e.g. nf.Scenario(): pybind11's generic message: __init__(): incompatible constructor arguments. 1. nanfsmc._core.Scenario(*, reference: object, disturbances: object = [], dura",
    'nf.Scenario.reference_at':
        "7 calls; e.g. <Scenario>.reference_at(): pybind11's generic message: reference_at(): incompatible function arguments. 1. (self: nanfsmc._core.Scenario, t_s: object, channel: object = 0",
    'nf.Trace.keys':
        "7 calls; e.g. <Trace>.keys([]): pybind11's generic message: keys(): incompatible function arguments. 1. (self: nanfsmc._core.Trace) -> list[str] Invoked with: <nanfsmc.Trace 400 sample",
    'nf.benchmark':
        "7 calls; e.g. nf.benchmark(): pybind11's generic message: benchmark(): incompatible function arguments. 1. (which: object) -> nanfsmc._core.Scenario Invoked with: ",
    'nf.calibrate':
        "1 calls; e.g. nf.calibrate(4.9450681454059686e+206): pybind11's generic message: calibrate(): incompatible function arguments. 1. (grid: nanfsmc._core.CalibrationGrid, threads: object,",
    'nf.controller_kinds':
        "12 calls; e.g. nf.controller_kinds(): pybind11's generic message: controller_kinds(): incompatible function arguments. 1. (plant: str) -> list[str] Invoked with: ",
    'nf.dc_motor_arm_ansmc':
        "7 calls; e.g. nf.dc_motor_arm_ansmc([]): pybind11's generic message: dc_motor_arm_ansmc(): incompatible function arguments. 1. () -> nanfsmc._core.Ansmc Invoked with: []",
    'nf.dc_motor_arm_benchmark':
        "9 calls; e.g. nf.dc_motor_arm_benchmark(2**64, 2**63): pybind11's generic message: dc_motor_arm_benchmark(): incompatible function arguments. 1. (time_scale: typing.SupportsFloat | typ",
    'nf.dc_motor_arm_nanfsmc':
        "7 calls; e.g. nf.dc_motor_arm_nanfsmc([]): pybind11's generic message: dc_motor_arm_nanfsmc(): incompatible function arguments. 1. () -> nanfsmc._core.Nanfsmc Invoked with: []",
    'nf.dc_motor_arm_pid':
        "7 calls; e.g. nf.dc_motor_arm_pid([]): pybind11's generic message: dc_motor_arm_pid(): incompatible function arguments. 1. () -> nanfsmc._core.Pid Invoked with: []",
    'nf.dc_motor_arm_rig':
        "11 calls; e.g. nf.dc_motor_arm_rig(no_such_argument=0.0): pybind11's generic message: dc_motor_arm_rig(): incompatible function arguments. 1. (seed: typing.SupportsInt | typing.Supports",
    'nf.error_indices':
        "8 calls; e.g. nf.error_indices(0.0, t_s=10**20): pybind11's generic message: error_indices(): incompatible function arguments. 1. (t_s: object, reference: object, output: object, begin",
    'nf.improvement_pct':
        "9 calls; e.g. nf.improvement_pct(): pybind11's generic message: improvement_pct(): incompatible function arguments. 1. (a: typing.SupportsFloat | typing.SupportsIndex, b: typing.Suppor",
    'nf.is_fault':
        "9 calls; e.g. nf.is_fault(): pybind11's generic message: is_fault(): incompatible function arguments. 1. (status: typing.Annotated[numpy.typing.ArrayLike, numpy.uint16]) -> object Invo",
    'nf.paper_rig':
        "5 calls; e.g. nf.paper_rig(noise_std=None): pybind11's generic message: paper_rig(): incompatible function arguments. 1. (delay_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, no",
    'nf.paper_study_runs':
        "12 calls; e.g. nf.paper_study_runs(0.01, 0.0, -1): pybind11's generic message: paper_study_runs(): incompatible function arguments. 1. (*, quick: bool = False, seeds: typing.SupportsInt",
    'nf.plant_kinds':
        "7 calls; e.g. nf.plant_kinds([]): pybind11's generic message: plant_kinds(): incompatible function arguments. 1. () -> list[str] Invoked with: []",
    'nf.qts_benchmark':
        "5 calls; e.g. nf.qts_benchmark(no_such_argument=0.0): pybind11's generic message: qts_benchmark(): incompatible function arguments. 1. (time_scale: object = 1.0) -> nanfsmc._core.Scena",
    'nf.qts_linearization_summary':
        "9 calls; e.g. nf.qts_linearization_summary(): pybind11's generic message: qts_linearization_summary(): incompatible function arguments. 1. (setting: object) -> str Invoked with: ",
    'nf.qts_pairing':
        "11 calls; e.g. nf.qts_pairing(0.01, 0.0, -1): pybind11's generic message: qts_pairing(): incompatible function arguments. 1. (setting: object = 'P-', pairing: object = 'rga') -> tuple[i",
    'nf.qts_rig':
        "11 calls; e.g. nf.qts_rig(no_such_argument=0.0): pybind11's generic message: qts_rig(): incompatible function arguments. 1. (seed: typing.SupportsInt | typing.SupportsIndex = 1, delay_s",
    'nf.quadruple_tank_equilibrium':
        "12 calls; e.g. nf.quadruple_tank_equilibrium(0.01, 0.0, -1): pybind11's generic message: quadruple_tank_equilibrium(): incompatible function arguments. 1. (params: object, v_V: object) ",
    'nf.quadruple_tank_linearize':
        "12 calls; e.g. nf.quadruple_tank_linearize(0.01, 0.0, -1): pybind11's generic message: quadruple_tank_linearize(): incompatible function arguments. 1. (params: object, v0_V: object) -> ",
    'nf.quadruple_tank_minimum_phase':
        "7 calls; e.g. nf.quadruple_tank_minimum_phase([]): pybind11's generic message: quadruple_tank_minimum_phase(): incompatible function arguments. 1. () -> nanfsmc._core.QuadrupleTank Inv",
    'nf.quadruple_tank_nonminimum_phase':
        "7 calls; e.g. nf.quadruple_tank_nonminimum_phase([]): pybind11's generic message: quadruple_tank_nonminimum_phase(): incompatible function arguments. 1. () -> nanfsmc._core.QuadrupleTa",
    'nf.quadruple_tank_operating_point':
        "9 calls; e.g. nf.quadruple_tank_operating_point(2**63, -1): pybind11's generic message: quadruple_tank_operating_point(): incompatible function arguments. 1. (params: object, h1_cm: ob",
    'nf.quadruple_tank_params':
        "9 calls; e.g. nf.quadruple_tank_params(): pybind11's generic message: quadruple_tank_params(): incompatible function arguments. 1. (setting: object) -> nanfsmc._core.QuadrupleTank Invo",
    'nf.quadruple_tank_v0':
        "9 calls; e.g. nf.quadruple_tank_v0(): pybind11's generic message: quadruple_tank_v0(): incompatible function arguments. 1. (setting: object) -> typing.Annotated[numpy.typing.NDArray[nu",
    'nf.scenario_kinds':
        "12 calls; e.g. nf.scenario_kinds(): pybind11's generic message: scenario_kinds(): incompatible function arguments. 1. (plant: str) -> list[str] Invoked with: ",
    'nf.simulate':
        "12 calls; e.g. nf.simulate(0.0, plant=10**20): pybind11's generic message: simulate(): incompatible function arguments. 1. (plant: nanfsmc._core.CoupledTank, controller: nanfsmc._core.N",
    'nf.spec_parameters':
        "9 calls; e.g. nf.spec_parameters(0, 'pid'): pybind11's generic message: spec_parameters(): incompatible function arguments. 1. (plant: str = 'coupled_tank', controller: str = 'nanfsmc'",
    'nf.total_variation':
        "7 calls; e.g. nf.total_variation(): pybind11's generic message: total_variation(): incompatible function arguments. 1. (command: object) -> float Invoked with: ",
    'nf.transients':
        "8 calls; e.g. nf.transients(no_such_argument=0.0): pybind11's generic message: transients(): incompatible function arguments. 1. (t_s: object, reference: object, output: object, event_",
    'nf.QuadrupleTankLinearization.transfer_matrix':
        "9 calls; e.g. <QuadrupleTankLinearization>.transfer_matrix(): pybind11's generic message: transfer_matrix(): incompatible function arguments. 1. (self: nanfsmc._core.QuadrupleTankLinearization, s: object) -> object",
}
