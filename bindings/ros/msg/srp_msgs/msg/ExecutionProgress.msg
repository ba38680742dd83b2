# Progress of "set the table": one message per executed step (srp_execution_step).
int32 index
string action
bool success
string message
string observed
float64 seconds
