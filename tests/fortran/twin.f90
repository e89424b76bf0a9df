! The paper's case (gamma = 0.5, Q-bar = 0.31e-5) through the Fortran module,
! printing a(N), W(N) and p(x) at fixed N; twin.c prints the same through the
! C API and ctest compares the two outputs character by character.
program twin
  use, intrinsic :: iso_c_binding, only: c_double
  use fretwear
  implicit none
  type(fw_params_t) :: prm
  type(fw_case_t) :: cs
  real(c_double) :: x(5) = [0.0d0, 1.0d-3, 2.5d-3, 4.0d-3, 4.9d-3], p(5)
  integer :: k, j
  integer, parameter :: keys(2) = [FW_SCALAR_A, FW_SCALAR_W]
  call prm%create(FW_UNITS_DIMENSIONLESS)
  call prm%set(FW_P_BAR, 0.631d-5)
  call prm%set(FW_Q_BAR, 0.31d-5)
  call prm%set(FW_KW_BAR, 0.0495d0)
  call prm%set(FW_D_BAR, 0.002d0)
  call prm%set(FW_GAMMA, 0.5d0)
  call prm%set(FW_KAPPA_BAR, 1.1d0)
  call prm%set(FW_KT_BAR, 0.57d0)
  call prm%set(FW_NODES, 60.0d0)
  call prm%set(FW_SCHEME, real(FW_SCHEME_BDF2, c_double))
  call cs%create(prm)
  do k = 1, 40
    call cs%step_block(real(10 * k, c_double))
    if (mod(k, 10) == 0) then
      call cs%pressure(x, p)
      write (*, '(es24.16e3, 2es24.16e3)') cs%scalar(FW_SCALAR_N), &
        cs%scalar(FW_SCALAR_A), cs%scalar(FW_SCALAR_W)
      write (*, '(5es24.16e3)') (p(j), j = 1, 5)
    end if
  end do
  ! then adaptive blocks, with the error estimates and the mesh part
  call cs%advance(2.0d4)
  call cs%estimate_mesh_error()
  write (*, '(6es24.16e3)') ((cs%scalar_error(keys(j), k), k = FW_ERROR_TIME, &
    FW_ERROR_TOTAL), j = 1, 2)
  call cs%field_error(FW_FIELD_PRESSURE, FW_ERROR_TOTAL, x, p)
  write (*, '(5es24.16e3)') (p(j), j = 1, 5)
  call cs%destroy()
  call cs%destroy() ! idempotent
  call prm%destroy()
end program
