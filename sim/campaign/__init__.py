"""The paper's Table 2 campaign, and Monte Carlo runs, in the simulated lab.

The command: `cli` (`marvin campaign`), `options` (its flags checked), `lab_cli` (`marvin sim lab`). What a
test is: `scenarios` (Table 2, the tumble suite, the Monte Carlo's draws), `labsetup` (the simulated lab
built for one), `service_plan` (`CampaignOptions`, the service processes and their environment). Running
it: `runner` (one test against the four services as processes: `run_test`), `processes` (those
processes), `chaos` (kills and floods during a run), `recorder` (the bus to MCAP), `live` (the progress
display), `runs` (a campaign's tests in turn); the Monte Carlo's closed loop in one process is
`montecarlo`, with `radio` (the gateway's core against the simulated Tellos) and `parallel` (over
processes or a Dask cluster). Judging it: `truth` (separations, contacts, crashes), `judge` (each dock
against the world), `motion` (the target's motion estimate against its truth), `results` (the records,
`build_result`), `report` and `summary` (Table 2, summary.json, the statistics).
"""
