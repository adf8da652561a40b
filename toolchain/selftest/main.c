/* Calls the known-length functions of loops.S with fixed arguments. */
void cyc_loop(int n);
void cyc_mult(int n);
void cyc_div(int n);
void cyc_loaduse(int n);
void cyc_call(int n);
int cyc_forbidden(int x);

int main(void) {
  cyc_loop(1);
  cyc_loop(1000);
  cyc_mult(100);
  cyc_div(10);
  cyc_loaduse(50);
  cyc_call(7);
  return cyc_forbidden(3) == 9 ? 0 : 1;
}
