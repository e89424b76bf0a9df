! A Fortran program outside the source tree, through the installed modules.
program consumer
  use, intrinsic :: iso_c_binding, only: c_double
  use fretwear
  implicit none
  type(fw_params_t) :: prm
  type(fw_case_t) :: cs
  integer :: k
  call prm%create(FW_UNITS_DIMENSIONLESS)
  call prm%set(FW_P_BAR, 0.631d-5)
  call prm%set(FW_Q_BAR, 0.31d-5)
  call prm%set(FW_KW_BAR, 0.0495d0)
  call prm%set(FW_D_BAR, 0.002d0)
  call prm%set(FW_GAMMA, 0.0d0)
  call prm%set(FW_NODES, 40.0d0)
  call cs%create(prm)
  do k = 1, 10
    call cs%step_cycle()
  end do
  write (*, '(a, a, a, es14.6)') 'consumer Fortran: fretwear ', fw_version(), &
    ', a(10) = ', cs%scalar(FW_SCALAR_A)
  call cs%destroy()
  call prm%destroy()
end program
