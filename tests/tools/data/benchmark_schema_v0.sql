-- The schema of a benchmark database of version 0 (PRAGMA user_version 0), as lesplan created it
-- before runs were UNIQUE per trial: the fixture of the migration test.
CREATE TABLE IF NOT EXISTS experiments
(id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
date DATETIME, seed VARCHAR(24), setup TEXT,
bench_name TEXT, environment TEXT, config_hash TEXT, config TEXT, progress_period REAL,
dimension INTEGER);
CREATE TABLE IF NOT EXISTS plannerConfigs
(id INTEGER PRIMARY KEY AUTOINCREMENT,
name VARCHAR(512) NOT NULL, settings TEXT);
CREATE UNIQUE INDEX IF NOT EXISTS plannerConfigsNameSettings ON plannerConfigs(name, settings);
CREATE TABLE IF NOT EXISTS enums
(name VARCHAR(512), value INTEGER, description TEXT,
PRIMARY KEY (name, value));
CREATE TABLE IF NOT EXISTS runs
(id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
approximate_solution BOOLEAN, best_cost REAL, collision_checks INTEGER, edges INTEGER,
error TEXT, first_solution_cost REAL, first_solution_iteration INTEGER,
first_solution_time REAL, graph_motions INTEGER, graph_states INTEGER, iterations INTEGER,
memory REAL, motion_checks INTEGER, path_cost REAL, planning_time REAL, rewirings INTEGER,
seed INTEGER, solution_length REAL, solution_segments INTEGER, solved BOOLEAN, state_checks INTEGER,
status ENUM, time REAL, trial INTEGER, wall_time REAL,
FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE INDEX IF NOT EXISTS runsExperimentPlannerTrial ON runs(experimentid, plannerid, trial);
CREATE TABLE IF NOT EXISTS progress
(runid INTEGER, time REAL,
best_cost REAL, collision_checks INTEGER, edges INTEGER, iterations INTEGER,
motion_checks INTEGER, rewirings INTEGER, state_checks INTEGER, vertices INTEGER,
PRIMARY KEY (runid, time),
FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS
SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time
FROM (SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved,
AVG(total_time) AS avg_total_time
FROM (SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
solved, time AS total_time
FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)
GROUP BY plannerid, experimentid) GROUP BY plannerName, experimentid ORDER BY avg_solved DESC,
avg_total_time ASC;
CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS
SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time
FROM (SELECT plannerid, plannerName, AVG(solved) AS avg_solved,
AVG(total_time) AS avg_total_time
FROM (SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
solved, time AS total_time
FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)
GROUP BY plannerid) GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC;
INSERT INTO enums VALUES ('status', 0, 'Unknown status'), ('status', 1, 'Invalid start'),
('status', 2, 'Invalid goal'), ('status', 3, 'Unrecognized goal type'), ('status', 4, 'Timeout'),
('status', 5, 'Approximate solution'), ('status', 6, 'Exact solution'), ('status', 7, 'Crash'),
('status', 8, 'Unknown status');
