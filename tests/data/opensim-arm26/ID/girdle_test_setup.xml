<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="20303">
    <InverseDynamicsTool name="arm26">
        <!--Name of the .osim file used to construct a model.-->
        <model_file>arm26.osim</model_file>
        <!--Directory used for writing results.-->
        <results_directory>Results</results_directory>       
        <!--Motion file (.mot) or storage file (.sto) containing the time history
	          of the generalized coordinates for the model. These can be specified
	          in place of the states file.-->
        <coordinates_file>arm26_InverseKinematics.mot</coordinates_file>
        <!--Low-pass cut-off frequency for filtering the coordinates_file data
	          (currently does not apply to states_file or speeds_file). A negative
	          value results in no filtering. The default value is -1.0, so no
	          filtering.-->
        <lowpass_cutoff_frequency_for_coordinates>6.0</lowpass_cutoff_frequency_for_coordinates>
        <time_range>0 1</time_range>
        <forces_to_exclude></forces_to_exclude>
        <output_gen_force_file>arm26_InverseDynamics.sto</output_gen_force_file>
        <coordinates_in_degrees>true</coordinates_in_degrees>
    </InverseDynamicsTool>
</OpenSimDocument>
