<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="20302">
	<AnalyzeTool name="arm26">
	<!--Name of the .osim file used to construct a model.-->
	<model_file> ../../opensim-arm26/arm26.osim </model_file>
		<!--Replace the model's force set with s