# Helpers of the cycle reports (bench/lines_cycles, bench/robots_cycles): the
# scripts put this file's text before their own awk program (mawk has no
# include). Arrays are a[1..n], numbers.
function sortn(a, n,    i, j, t) {  # insertion sort
  for (i = 2; i <= n; ++i) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; --j) a[j + 1] = a[j]; a[j + 1] = t }
}
function med(a, n) { sortn(a, n); return a[int((n + 1) / 2)] }  # lower median: an observed value
function worst(a, n,    i, w) { w = a[1]; for (i = 2; i <= n; ++i) if (a[i] > w) w = a[i]; return w }
function ms(c) { return sprintf("%.2f ms", c / 100000) }  # cycles at 100 MHz
function num(v,    s, t) {  # 1234567 -> 1,234,567
  s = sprintf("%d", v); t = ""
  while (length(s) > 3) { t = "," substr(s, length(s) - 2) t; s = substr(s, 1, length(s) - 3) }
  return s t
}
