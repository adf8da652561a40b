# Known-length code for the cycle counter's self-test (toolchain/selftest/run).
# Every function is hand-written so its exact instruction and cycle counts
# follow from its argument n >= 1; the expected values are in run.
	.option	pic0		# non-PIC, like the core: jal is one instruction
	.set	noreorder
	.set	nomacro
	.text

# 3n + 2 instructions, 3n + 2 cycles.
	.globl	cyc_loop
	.type	cyc_loop, @function
cyc_loop:
1:	addiu	$4, $4, -1
	bne	$4, $0, 1b
	nop
	jr	$31
	nop
	.size	cyc_loop, .-cyc_loop

# 4n + 2 instructions; each MULT costs 5: 8n + 2 cycles.
	.globl	cyc_mult
	.type	cyc_mult, @function
cyc_mult:
1:	mult	$4, $4
	addiu	$4, $4, -1
	bne	$4, $0, 1b
	nop
	jr	$31
	nop
	.size	cyc_mult, .-cyc_mult

# 4n + 2 instructions; each DIVU costs 37: 40n + 2 cycles.
	.globl	cyc_div
	.type	cyc_div, @function
cyc_div:
1:	divu	$0, $4, $4
	addiu	$4, $4, -1
	bne	$4, $0, 1b
	nop
	jr	$31
	nop
	.size	cyc_div, .-cyc_div

# 5n + 2 instructions; the ADDU reads the register loaded just before it, a
# one-cycle interlock: 6n + 2 cycles. (The LW of the next iteration follows
# the NOP, so no other pair stalls.)
	.globl	cyc_loaduse
	.type	cyc_loaduse, @function
cyc_loaduse:
1:	lw	$8, 0($29)
	addu	$9, $8, $8
	addiu	$4, $4, -1
	bne	$4, $0, 1b
	nop
	jr	$31
	nop
	.size	cyc_loaduse, .-cyc_loaduse

# Calls cyc_loop(n): 8 own instructions + 3n + 2 = 3n + 10, cycles the same.
	.globl	cyc_call
	.type	cyc_call, @function
cyc_call:
	addiu	$29, $29, -8
	sw	$31, 4($29)
	jal	cyc_loop
	nop
	lw	$31, 4($29)
	addiu	$29, $29, 8
	jr	$31
	nop
	.size	cyc_call, .-cyc_call

# MIPS32's MUL, which the VR4300 lacks: the counter must reject it.
	.globl	cyc_forbidden
	.type	cyc_forbidden, @function
cyc_forbidden:
	.set	push
	.set	mips32
	mul	$2, $4, $4
	.set	pop
	jr	$31
	nop
	.size	cyc_forbidden, .-cyc_forbidden
