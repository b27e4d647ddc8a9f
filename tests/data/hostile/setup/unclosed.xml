<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="20302">
	<AnalyzeTool name="arm26">
	<!--Name of the .osim file used to construct a model.-->
	<model_file> ../../opensim-arm26/arm26.osim </model_file>
		<!--Replace the model's force set with sets specified in
		    <force_set_files>? If false, the force set is appended to.-->
  <replace_force_set> false </replace_force_set>
		<!--List of xml files used to construct an force set for the model.-->
  <force_set_files> </force_set_files>
  <!--Directory used for writing results.-->
	<results_directory> Results </results_directory>
		<!--Output precision.  It is 8 by default.-->
	<output_precision> 20 </output_precision>
	<!--Initial time for the simulation.-->
		<initial_time>       0.250000000 </initial_time>
	<!--Final time for the simulation.-->
		<final_time>       0.75000000 </final_time>
	<!--Flag indicating whether or not to compute equilibrium values for
	    states other than the coordinates or speeds.  For example, equilibrium
	    muscle fiber lengths or muscle forces.-->
	<solve_for_equilibrium_for_auxiliary_states> false </solve_for_equilibrium_for_auxiliary_states>
		<!--Maximum number of integrator steps.-->
		<maximum_number_of_integrator_steps> 20000 </maximum_number_of_integrator_steps>
		<!--Maximum integration step size.-->
		<maximum_integrator_step_size>       1.00000000 </maximum_integrator_step_size>
		<!--Minimum integration step size.-->
		<minimum_integrator_step_size>       0.00000001 </minimum_integrator_step_size>
		<!--Integrator error tolerance. When the error is greater, the integrator
		    step size is decreased.-->
		<integrator_error_tolerance>       0.00001000 </integrator_error_tolerance>
	<!--Set of analyses to be run during the investigation.-->
	<AnalysisSet name="Analyses">
		<objects>
			<StaticOptimization name="StaticOptimization">
				<!--Flag (true or false) specifying whether whether on. True by default.-->
				<on> true </on>
				<!--Start time.-->
					<start_time>       0.00000000 </start_time>
				<!--End time.-->
					<end_time>       1.00000000 </end_time>
				<!--Specifies how often to store results during a simulation. More
				    specifically, the interval (a positive integer) specifies how many
				    successful integration steps should be taken before results are
				    recorded again.-->
				<step_interval> 1 </step_interval>
				<!--Flag (true or false) indicating whether the results are in degrees or
				    not.-->
				<in_degrees> true </in_degrees>
					<!--If true, the model's own force set will be used in the static
					    optim