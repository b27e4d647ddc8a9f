<root><a/></root>
